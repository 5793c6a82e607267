// compute ID GROUP ke/atom
#include "commands/commands.h"
#include "commands/particle_value_compute.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addParticleValueCompute(session, args, kKineticEnergyAtom);
}
}  // namespace

Entry computeKeAtomEntry() {
  return {EntryKind::ComputeStyle,
          "ke/atom",
          "the kinetic energy of every particle",
          "compute ID GROUP ke/atom",
          R"help(The kinetic energy m v^2 / 2 of each particle of GROUP in J (0 outside it), as
LAMMPS's compute ke/atom; for dumps (c_ID) and compute reduce.

No arguments.

Example:
  compute kea all ke/atom
  compute kmax all reduce max c_kea)help",
          run};
}

}  // namespace sph::commands
