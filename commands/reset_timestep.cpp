// reset_timestep N
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "N, the new step number");
  System& s = session.system();
  s.step = args.nonNegativeInteger(1, "N, the new step number (an integer >= 0)");
  // Every dump writes again at its next multiple of N, as if it had not written before: the
  // new steps are not those it wrote.
  for (const auto& dump : s.dumps) dump->lastWrittenStep = -1;
}
}  // namespace

Entry resetTimestepEntry() {
  return {EntryKind::Command,
          "reset_timestep",
          "set the step counter",
          "reset_timestep N",
          R"help(Sets the step counter to N (an integer >= 0), as LAMMPS's reset_timestep: the
next run counts on from N, and thermo, dumps, fix print and restart files go by the new steps
(a dump or restart file of a step already written is written again). The simulated time t is
unchanged. The next run then starts afresh, computing the forces from the state, rather than
continuing the last run exactly (its step is part of what it continues from). read_restart
restores the step that the file holds.

Example:
  run 1000
  reset_timestep 0
  run 5000)help",
          run};
}

}  // namespace sph::commands
