// compute ID GROUP sph/p/atom
#include "app/session.h"
#include "commands/commands.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 0, 0, "no arguments after sph/p/atom");
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeParticleValue>(
      args[1], args[2], *system.groups.bit(args[2]), kPressureAtom));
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

Example:
  compute pp all sph/p/atom
  compute pmean fluid reduce ave c_pp)help",
      run};
}

}  // namespace sph::commands
