#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "app/registry.h"
#include "core/expression.h"
#include "core/log.h"
#include "core/variables.h"
#include "state/system.h"

namespace sph {

class Interpreter;

// Bounds on what one session may do. Users get the defaults (create_atoms refuses more than
// 1e9 particles or lattice points, nothing else is bounded); the fuzzing harness sets small
// ones so that every input ends quickly.
struct SessionLimits {
  double maxParticles = 1e9;      // particles in the scene; lattice points create_atoms scans
  std::int64_t maxRunSteps = -1;  // steps of one run command (-1: no bound)
  std::int64_t maxLines = -1;     // input lines executed (-1: no bound)
};

// Everything one run of sph owns: the registry it dispatches through, the log, the variables,
// the engine state and the interpreter reading the input. Commands receive it.
class Session {
 public:
  explicit Session(const Registry& registry);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const Registry& registry() const { return registry_; }
  Log& log() { return log_; }
  Variables& variables() { return variables_; }
  const Variables& variables() const { return variables_; }
  System& system() { return system_; }
  const System& system() const { return system_; }
  Interpreter& interpreter() { return *interpreter_; }
  ExpressionHost& expressionHost() { return *host_; }

  // Parses and evaluates an expression now (for `$(...)`, `if`, `print`). Throws InputError
  // naming the expression and the problem.
  double evaluate(const std::string& expression);
  // The text `${name}` stands for. Throws InputError for an undefined variable.
  std::string variableText(const std::string& name);
  // `$`-substitutes text the reader left alone because it was quoted (`print`, `if`).
  std::string substitute(std::string_view text);

  // `clear`: back to the empty engine state; variables, log and settings stay.
  void clear();

  // read_restart is replaying a file's commands: files that outputs started before are
  // continued, not started again, and nothing is recorded in the journal.
  bool restoring() const { return restoring_; }
  void setRestoring(bool on) { restoring_ = on; }

  SessionLimits limits;
  bool safeMode = false;     // -safe: `shell` is refused
  bool interactive = false;  // reading from the terminal

 private:
  const Registry& registry_;
  Log log_;
  Variables variables_;
  System system_;
  bool restoring_ = false;
  std::unique_ptr<ExpressionHost> host_;
  std::unique_ptr<Interpreter> interpreter_;
};

}  // namespace sph
