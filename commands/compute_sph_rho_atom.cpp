// compute ID GROUP sph/rho/atom
#include "commands/commands.h"
#include "commands/particle_value_compute.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addParticleValueCompute(session, args, kDensityAtom);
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
