// compute ID GROUP sph/rho/atom
#include "app/session.h"
#include "commands/commands.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 0, 0, "no arguments after sph/rho/atom");
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeParticleValue>(
      args[1], args[2], *system.groups.bit(args[2]), kDensityAtom));
}
}  // namespace

Entry computeSphRhoAtomEntry() {
  return {EntryKind::ComputeStyle,
          "sph/rho/atom",
          "the density of every particle",
          "compute ID GROUP sph/rho/atom",
          R"help(The density rho (kg/m^3) of each particle of GROUP (0 outside it), for dumps (c_ID)
and compute reduce. LIGGGHTS-PFM calls it meso_rho/atom.

No arguments.

Example:
  compute prho all sph/rho/atom
  dump text all custom 100 out/d.*.txt id x y c_prho)help",
          run};
}

}  // namespace sph::commands
