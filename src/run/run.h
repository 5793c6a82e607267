#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/expression.h"
#include "core/log.h"
#include "core/variables.h"
#include "state/system.h"

namespace sph {

// What a run needs from the session that holds it: the state, the log, the expressions of
// thermo and fixes, and two ways back into the layers above it: the interpreter, for the
// commands of `run N every M "CMD"`, and the restart writer, for `restart N FILE`.
struct RunEnvironment {
  System& system;
  Log& log;
  ExpressionHost& expressions;
  const Variables& variables;
  std::function<void(const std::string& line)> executeLine;
  std::function<void(const std::string& path)> writeRestart;
};

// `run N [upto] [every M "CMD" ...]`, validated.
struct RunParams {
  std::int64_t steps = 0;             // steps to advance (upto already converted)
  std::int64_t every = 0;             // 0: no every
  std::vector<std::string> commands;  // run between chunks of `every` steps
};

// Advances the system. On a RunError the last good state (the one before the failing step)
// is restored and the error propagates.
void runSteps(const RunEnvironment& env, const RunParams& params);

}  // namespace sph
