#pragma once
#include <atomic>
#include <string>

namespace sph {

// Set by a signal handler (Ctrl-C in the interactive shell; SIGINT or SIGTERM while a script
// runs): the run loop stops cleanly between steps when it sees it, and a script stops before
// its next command.
inline std::atomic<bool> interruptRequested{false};
// The signal that set it (SIGINT unless SIGTERM).
inline std::atomic<int> interruptSignal{0};

// For a script (not the shell): the first SIGINT or SIGTERM asks the run to stop after the
// current step, so that the state stays that of a whole step, the output written so far is
// complete and the program exits with status 128 + the signal's number; a second one ends the
// program at once (every file is written to a temporary name and renamed, so none is left
// half-written).
void installScriptInterruptHandlers();

// "Ctrl-C" for SIGINT, "SIGTERM" for SIGTERM: how messages name what stopped a run.
std::string interruptName();

// For a long command other than run (create_atoms over a huge lattice): throws RunError
// "interrupted (Ctrl-C)" when a signal asked to stop, and takes the request, as the run loop
// does between steps. Cheap enough for every few thousand items of work.
void stopIfInterrupted();

}  // namespace sph
