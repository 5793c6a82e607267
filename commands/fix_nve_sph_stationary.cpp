// fix ID GROUP nve/sph/stationary
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_nve_sph.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixNveSph>(session, args, true);
}
}  // namespace

Entry fixNveSphStationaryEntry() {
  return {EntryKind::FixStyle,
          "nve/sph/stationary",
          "fixed wall particles: density evolves",
          "fix ID GROUP nve/sph/stationary",
          R"help(For boundary (wall) particles: their density (and energy) evolve with the same
scheme as nve/sph, so they build up pressure and keep fluid out, but their positions and
velocities stay as they are.

LAMMPS's SPH package spells this fix sph/stationary, which sph accepts too.

Example:
  fix walls boundary nve/sph/stationary)help",
          run};
}

}  // namespace sph::commands
