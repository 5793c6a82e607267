// compute ID GROUP sph/e/atom
#include "app/session.h"
#include "commands/commands.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 0, 0, "no arguments after sph/e/atom");
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeParticleValue>(
      args[1], args[2], *system.groups.bit(args[2]), kEnergyAtom));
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
