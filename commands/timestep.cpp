// timestep DT
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "DT, the time step in s");
  session.system().dt = args.positiveReal(1, "DT, the time step in s (> 0)");
}
}  // namespace

Entry timestepEntry() {
  return {EntryKind::Command,
          "timestep",
          "set the time step",
          "timestep DT",
          R"help(Sets the time step DT in seconds (default 1e-8, LAMMPS's for units si). fix dt/sph
replaces it every step. For weakly compressible SPH DT of about 0.1 to 0.2 h/c0 is stable
(fix check/timestep/sph reports the limit).

Example:
  timestep 1e-5)help",
          run};
}

}  // namespace sph::commands
