// fix ID GROUP sph/density/summation [every N]
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_sph_density.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 0, 2, "[every N] after sph/density/summation");
  int every = 1;
  if (args.size() > 4) {
    args.choice(4, {"every"}, "every");
    every = static_cast<int>(args.positiveInteger(5, "N, a positive number of steps"));
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixSphDensityKernelSum>(
                 t.id, t.group, t.groupBit, FixSphDensityKernelSum::Kind::Summation, every));
}
}  // namespace

Entry fixSphDensitySummationEntry() {
  return {EntryKind::FixStyle,
          "sph/density/summation",
          "density as the kernel sum",
          "fix ID GROUP sph/density/summation [every N]",
          R"help(Sets rho_a = sum_b m_b W_ab (the particle itself included) for the group's
particles every N steps (default 1), before the equations of state. Exact for any mass
ratio, but a free surface shows the missing neighbours as a lower density.

LIGGGHTS's fix of the same name sums every step and takes no every. LAMMPS computes
a summation density with pair_style sph/rhosum N (its quadric kernel), which sph also runs;
this fix uses the pair style's own kernel.

Example:
  fix density all sph/density/summation every 1)help",
          run};
}

}  // namespace sph::commands
