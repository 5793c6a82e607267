#pragma once
#include <atomic>

namespace sph {

// Set by the interactive shell's Ctrl-C handler while a command (a run) is going; the run
// loop stops cleanly between steps when it sees it.
inline std::atomic<bool> interruptRequested{false};

}  // namespace sph
