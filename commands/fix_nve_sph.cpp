// fix ID GROUP nve/sph
#include "fixes/fix_nve_sph.h"

#include "commands/commands.h"
#include "commands/fix_support.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixNveSph>(session, args, false);
}
}  // namespace

Entry fixNveSphEntry() {
  return {EntryKind::FixStyle,
          "nve/sph",
          "integrate position, velocity, density and energy",
          "fix ID GROUP nve/sph",
          R"help(Advances x, v, rho (with fix sph/density/continuity) and e (where a pair term
gives de/dt: an idealgas equation of state, heatConduction, LAMMPS's styles) of the group with a kick-drift-kick (velocity Verlet) scheme that is
second order in time. Forces at the new step are evaluated with the density and energy
predicted to that step, so density does not lag half a step behind positions; time steps
up to about 0.2 h/c0 are stable.

Example:
  fix integrate fluid nve/sph)help",
          run};
}

}  // namespace sph::commands
