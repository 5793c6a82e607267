// fix ID GROUP sph/density/diffusion DELTA [hydrostatic yes|no]
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_sph_density.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 1, 3, "DELTA [hydrostatic yes|no] after sph/density/diffusion");
  const double delta = args.positiveReal(4, "DELTA, the diffusion coefficient (> 0, about 0.1)");
  bool hydrostatic = false;
  if (args.size() > 5) {
    args.choice(5, {"hydrostatic"}, "hydrostatic (the only keyword) after DELTA");
    hydrostatic = args.choice(6, {"yes", "no"}, "yes or no after hydrostatic") == 0;
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixSphDensityDiffusion>(t.id, t.group, t.groupBit, delta,
                                                               hydrostatic));
}
}  // namespace

Entry fixSphDensityDiffusionEntry() {
  return {EntryKind::FixStyle,
          "sph/density/diffusion",
          "delta-SPH density diffusion",
          "fix ID GROUP sph/density/diffusion DELTA [hydrostatic yes|no]",
          R"help(Adds the delta-SPH diffusive term of Molteni & Colagrossi (2009) to the continuity
equation (which must be on: fix sph/density/continuity):
  D_a = 2 DELTA H cbar_ab sum_b (rho_a - rho_b) (1/r dW/dr) m_b/rho_b
with cbar_ab the mean sound speed of the pair and H the pair style's smoothing length. It
damps the spurious pressure noise of weakly compressible SPH; DELTA = 0.1 is the usual value
(Antuono et al. 2010). The term acts on every pair; GROUP is not used.

  DELTA             dimensionless, > 0; no default
  hydrostatic yes   diffuse rho_a - rho_b less the difference a column at rest has under
                    gravity (Fourtakas et al. 2019, Comput. Fluids 190:346):
                      rho_a - rho_b - rhobar_ab g.x_ab / cbar_ab^2
                    with rhobar_ab and cbar_ab the pair's mean density and sound speed, which
                    is dp/c^2 for any equation of state. Without it, the term diffuses the
                    hydrostatic density gradient itself: a deep tank at rest sinks and its
                    pressure drifts by several per cent. g is that of the scene's fix gravity
                    (there must be exactly one). Default: no.

LAMMPS's SPH package has no density diffusion. DualSPHysics calls the two forms DensityDT = 1
(Molteni) and 2 (Fourtakas, there with the Tait equation's rho0 and c0 where sph takes the
pair's local state).

Examples:
  fix diffusion all sph/density/diffusion 0.1
  fix diffusion all sph/density/diffusion 0.1 hydrostatic yes)help",
          run};
}

}  // namespace sph::commands
