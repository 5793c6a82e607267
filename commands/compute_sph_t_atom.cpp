// compute ID GROUP sph/t/atom
#include "commands/commands.h"
#include "commands/particle_value_compute.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addParticleValueCompute(session, args, kTemperatureAtom);
}
}  // namespace

Entry computeSphTAtomEntry() {
  return {EntryKind::ComputeStyle,
          "sph/t/atom",
          "the temperature of every particle, e/cv (LAMMPS's esph/cv)",
          "compute ID GROUP sph/t/atom",
          R"help(The temperature of each particle of GROUP (0 outside it): its specific internal
energy e over its specific heat capacity cv (set ... cv or sph/cv; 1 unless set), which is
LAMMPS's esph/cv. For dumps (c_ID) and compute reduce.

No arguments.

Example:
  set group all sph/cv 1.0
  compute T all sph/t/atom
  compute Tmax all reduce max c_T)help",
          run};
}

}  // namespace sph::commands
