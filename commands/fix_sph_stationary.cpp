// fix ID GROUP sph/stationary (LAMMPS's SPH integrator for walls)
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_nve_sph.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixNveSph>(session, args, true, FixNveSph::Scheme::Lammps);
}
}  // namespace

Entry fixSphStationaryEntry() {
  return {EntryKind::FixStyle,
          "sph/stationary",
          "LAMMPS's SPH integrator for walls: rho and e only, half a step behind",
          "fix ID GROUP sph/stationary",
          R"help(LAMMPS's fix sph/stationary, for scripts written for LAMMPS's SPH package: x and
v of the group stay as they are, and rho and e advance by LAMMPS's equations, half a step
before the forces and half after:
  rho += dt/2 drho/dt, e += dt/2 de/dt;  forces;  rho += dt/2 drho/dt, e += dt/2 de/dt
sph's own nve/sph/stationary advances them a whole step before the forces (see fix sph).

Example:
  fix integrate_bc boundary sph/stationary)help",
          run};
}

}  // namespace sph::commands
