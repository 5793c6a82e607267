#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

class Session;

// The restart file of a session (its format: io/restart_format.h): its complete state, so that
// a run read back from it goes on exactly as if it had never stopped (same thread count), bit
// for bit.

// Writes the session's state to `path`, a temporary file renamed into place. Throws RunError
// "cannot write 'PATH': REASON".
void writeRestartFile(const Session& session, const std::string& path);

// What read_restart reports.
struct RestartSummary {
  std::string writtenBy;  // sph version
  std::int64_t step = 0;
  double time = 0.0;
  size_t particles = 0, fixes = 0, dumps = 0;
  size_t variablesRestored = 0;
  std::vector<std::string> variablesKept;  // defined already, left as they are
};

// Replaces the session's scene (it must have no box) by the file's: replays its journal with
// output muted, loading the scene where its create_box or read_data stood, then restores the
// run state, the fixes' and dumps' state and the variables not defined already (as with
// `-var`, those defined before win). On any error the state is left as it was. Throws
// InputError "read_restart: 'PATH' ...".
RestartSummary readRestartFile(Session& session, const std::string& path);

}  // namespace sph
