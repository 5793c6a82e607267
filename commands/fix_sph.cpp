// fix ID GROUP sph (LAMMPS's SPH integrator)
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_nve_sph.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixNveSph>(session, args, false, FixNveSph::Scheme::Lammps);
}
}  // namespace

Entry fixSphEntry() {
  return {EntryKind::FixStyle,
          "sph",
          "LAMMPS's SPH integrator (fix sph): nve/sph with rho and e half a step behind",
          "fix ID GROUP sph",
          R"help(LAMMPS's fix sph, for scripts written for LAMMPS's SPH package. It advances x,
v, rho and e of the group by LAMMPS's equations: the kick-drift-kick of nve/sph for x and v,
the forces evaluated with the velocity extrapolated a whole step (LAMMPS's vest), but with
rho and e advanced only half a step for them:
  rho += dt/2 drho/dt, e += dt/2 de/dt, v* = v + dt a, v += dt/2 a, x += dt v
  forces at (x, v*, rho, e)
  v += dt/2 a, rho += dt/2 drho/dt, e += dt/2 de/dt
sph's own nve/sph advances rho and e a whole step before the forces, so they do not lag
behind the positions; the final rho, e and v are the same formulas. rho evolves where the
scene has fix sph/density/continuity, e where its equation of state is idealgas.

Example:
  fix integrate water sph)help",
          run};
}

}  // namespace sph::commands
