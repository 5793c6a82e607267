// fix ID GROUP sph/density/corr shepard every N
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_sph_density.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 3, 3, "shepard every N after sph/density/corr");
  args.choice(4, {"shepard"}, "shepard (the only density correction)");
  args.choice(5, {"every"}, "every");
  const int every = static_cast<int>(args.positiveInteger(6, "N, a positive number of steps"));
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixSphDensityKernelSum>(
                          t.id, t.group, t.groupBit, FixSphDensityKernelSum::Kind::Shepard, every));
}
}  // namespace

Entry fixSphDensityCorrEntry() {
  return {EntryKind::FixStyle,
          "sph/density/corr",
          "Shepard density filter",
          "fix ID GROUP sph/density/corr shepard every N",
          R"help(Every N steps replaces the density of the group's particles by its Shepard
(zeroth-order) interpolation rho_a = sum_b m_b W_ab / sum_b (m_b/rho_b) W_ab, which removes
the high-frequency noise the continuity equation accumulates (Colagrossi & Landrini 2003).

As LIGGGHTS's fix of the same name (shepard is its only style too). LAMMPS's SPH
package has no density filter.

Example:
  fix filter all sph/density/corr shepard every 30)help",
          run};
}

}  // namespace sph::commands
