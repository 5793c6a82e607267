// compute ID GROUP sph/p/atom
#include "commands/commands.h"
#include "commands/particle_value_compute.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addParticleValueCompute(session, args, kPressureAtom);
}
}  // namespace

Entry computeSphPAtomEntry() {
  return {
      EntryKind::ComputeStyle,
      "sph/p/atom",
      "the pressure of every particle",
      "compute ID GROUP sph/p/atom",
      R"help(The pressure p (Pa) of each particle of GROUP (0 outside it), from the last equation of
state evaluation, for dumps (c_ID) and compute reduce.

No arguments.

sph's own: LAMMPS's SPH package has sph/rho/atom, sph/e/atom and sph/t/atom (also
in sph) but no pressure compute.

Example:
  compute pp all sph/p/atom
  compute pmean fluid reduce ave c_pp)help",
      run};
}

}  // namespace sph::commands
