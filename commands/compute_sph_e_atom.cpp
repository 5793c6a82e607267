// compute ID GROUP sph/e/atom
#include "commands/commands.h"
#include "commands/particle_value_compute.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addParticleValueCompute(session, args, kEnergyAtom);
}
}  // namespace

Entry computeSphEAtomEntry() {
  return {EntryKind::ComputeStyle,
          "sph/e/atom",
          "the internal energy of every particle (LAMMPS's esph)",
          "compute ID GROUP sph/e/atom",
          R"help(The internal energy of each particle of GROUP in J (0 outside it): its mass times
its specific internal energy e, which LAMMPS's SPH package keeps as esph. For dumps (c_ID)
and compute reduce: `compute reduce sum` of it is the group's internal energy, as in LAMMPS.

No arguments.

Example:
  compute ie all sph/e/atom
  compute esph all reduce sum c_ie)help",
          run};
}

}  // namespace sph::commands
