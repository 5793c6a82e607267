// fix ID GROUP sph/density/diffusion DELTA
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_sph_density.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 1, 1, "DELTA after sph/density/diffusion");
  const double delta = args.positiveReal(4, "DELTA, the diffusion coefficient (> 0, about 0.1)");
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixSphDensityDiffusion>(t.id, t.group, t.groupBit, delta));
}
}  // namespace

Entry fixSphDensityDiffusionEntry() {
  return {EntryKind::FixStyle,
          "sph/density/diffusion",
          "delta-SPH density diffusion",
          "fix ID GROUP sph/density/diffusion DELTA",
          R"help(Adds the delta-SPH diffusive term of Molteni & Colagrossi (2009) to the continuity
equation (which must be on: fix sph/density/continuity):
  D_a = 2 DELTA h cbar_ab sum_b (rho_a - rho_b) (1/r dW/dr) m_b/rho_b
with cbar_ab the mean sound speed of the pair. It damps the spurious pressure noise of
weakly compressible SPH; DELTA = 0.1 is the usual value (Antuono et al. 2010).

Example:
  fix diffusion all sph/density/diffusion 0.1)help",
          run};
}

}  // namespace sph::commands
