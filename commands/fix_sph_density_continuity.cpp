// fix ID GROUP sph/density/continuity
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_sph_density.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixSphDensityContinuity>(session, args);
}
}  // namespace

Entry fixSphDensityContinuityEntry() {
  return {EntryKind::FixStyle,
          "sph/density/continuity",
          "density from the continuity equation",
          "fix ID GROUP sph/density/continuity",
          R"help(Switches on the continuity equation drho_a/dt = sum_b m_b v_ab . grad_a W_ab
(Monaghan 1992) in the pair loop; nve/sph and nve/sph/stationary advance rho with it. The
group argument is kept for LAMMPS compatibility: the rate is computed for every particle.

Example:
  fix density all sph/density/continuity)help",
          run};
}

}  // namespace sph::commands
