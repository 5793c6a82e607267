#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

class Session;

// `run N [upto] [every M "CMD" ...]`, validated.
struct RunParams {
  std::int64_t steps = 0;             // steps to advance (upto already converted)
  std::int64_t every = 0;             // 0: no every
  std::vector<std::string> commands;  // run between chunks of `every` steps
};

// Advances the system. On a RunError the last good state (the one before the failing step)
// is restored and the error propagates.
void runSteps(Session& session, const RunParams& params);

}  // namespace sph
