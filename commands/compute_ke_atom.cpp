// compute ID GROUP ke/atom
#include "app/session.h"
#include "commands/commands.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 0, 0, "no arguments after ke/atom");
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeParticleValue>(
      args[1], args[2], *system.groups.bit(args[2]), kKineticEnergyAtom));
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
