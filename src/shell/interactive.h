#pragma once

namespace sph {

class Session;

// The interactive shell on a terminal: GNU readline with history in ~/.sph_history (or
// $SPH_HISTORY), TAB completion, a continuation prompt after `&` or an open `"""`; Ctrl-C
// clears the line, Ctrl-D ends. An error is printed and the prompt returns. Returns the exit
// status (0, or the status given to `quit`).
int runInteractiveShell(Session& session);

}  // namespace sph
