// run N [upto] [every M "CMD" ...]
#include "run/run.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "app/restart_file.h"
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
// A run whose step count or simulated time would leave what a 64-bit integer or a double
// holds is refused before it starts, as is a time step too small to change t (t + dt == t):
// either would run on with a wrong clock and no particle moving.
void refuseUnrepresentable(const System& s, std::int64_t steps, const Args& args) {
  if (steps == 0) return;
  const std::int64_t room = std::numeric_limits<std::int64_t>::max() - s.step;
  if (steps > room) {
    args.fail(1, fmt::format("at most {} steps from step {} (the step counter is a 64-bit "
                             "integer)",
                             room, s.step));
  }
  const double end = s.time + static_cast<double>(steps) * s.dt;
  if (!std::isfinite(end)) {
    args.failWith(1, fmt::format("expected a run that ends at a finite time, got t = {:.6g} s "
                                 "+ {} steps of dt = {:.6g} s",
                                 s.time, steps, s.dt));
  }
  if (s.time + s.dt == s.time) {
    args.failWith(0, fmt::format("expected a time step that advances t = {:.6g} s, got dt = "
                                 "{:.6g} s (t + dt == t in double precision)",
                                 s.time, s.dt));
  }
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "N [upto] [every M \"CMD\" ...]");
  RunParams params;
  params.steps = args.nonNegativeInteger(1, "N, a number of steps (>= 0)");
  size_t i = 2;
  if (i < args.size() && args[i] == "upto") {
    const std::int64_t now = session.system().step;
    if (params.steps < now) {
      args.fail(1, fmt::format("a step at or after the current step {} with upto", now));
    }
    params.steps -= now;
    ++i;
  }
  if (session.limits.maxRunSteps >= 0 && params.steps > session.limits.maxRunSteps) {
    args.fail(1,
              fmt::format("at most {} steps (this session's limit)", session.limits.maxRunSteps));
  }
  refuseUnrepresentable(session.system(), params.steps, args);
  if (i < args.size()) {
    args.choice(i, {"every"}, "upto or every");
    params.every = args.positiveInteger(i + 1, "M after every, a positive number of steps");
    for (i += 2; i < args.size(); ++i) {
      if (args[i] != "NULL") params.commands.push_back(args[i]);
    }
  }
  const RunEnvironment env{
      session.system(),
      session.log(),
      session.expressionHost(),
      session.variables(),
      [&session](const std::string& line) { session.interpreter().executeLine(line); },
      [&session](const std::string& path) { writeRestartFile(session, path); }};
  runSteps(env, params);
}
}  // namespace

Entry runEntry() {
  return {EntryKind::Command,
          "run",
          "advance the simulation",
          "run N [upto] [every M \"CMD\" ...]",
          R"help(Advances N time steps (with upto: until step N). Thermo output follows thermo and
thermo_style; dumps are written at their steps; on a terminal a progress line shows the
percentage, steps/s and the time left (never in the log or in piped output). The run ends
with a summary: loop time, steps/s, particle-steps/s and neighbour-list builds.

Threads: a run takes the OpenMP threads asked for (OMP_NUM_THREADS; all CPUs by default)
but fewer while other processes keep the CPUs busy, one where that is faster (steps of a few
milliseconds), and no more than one per 800 particles (the run header says so); results are
the same bit for bit whatever the count, and the summary says when it took fewer.
SPH_FIXED_THREADS=1 in the environment keeps the count asked for.

With every M, the run is split into chunks of M steps and each quoted command runs after
each chunk (NULL for none), as in LAMMPS; each chunk is set up anew (neighbour lists and
forces), so for a time series prefer fix print. One summary covers the whole run.

A run that goes wrong (non-finite values, a Tait density outside [0.5, 2] rho0, a particle
leaving a fixed boundary, a time step above the stability limit) stops with an error naming
the step, the particle and the quantity, and keeps the state of the last good step.

Examples:
  run 1000
  run 20000 upto
  run 10000 every 1000 "print 'step $(step): t = $(time)'")help",
          run};
}

}  // namespace sph::commands
