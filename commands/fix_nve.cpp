// fix ID GROUP nve: LAMMPS's and LIGGGHTS's plain integrator, on SPH particles nve/sph.
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_nve_sph.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  installWordlessFix<FixNveSph>(session, args, false);
  session.log().note(
      "fix nve: sph's particles are SPH particles, so this is fix nve/sph (velocity Verlet for "
      "x and v, with rho and e advanced where the density and energy equations give them), as "
      "LIGGGHTS's nve with its density fix; nve/sph is sph's own name for it");
}
}  // namespace

Entry fixNveEntry() {
  return {EntryKind::FixStyle,
          "nve",
          "LAMMPS's plain integrator: nve/sph here",
          "fix ID GROUP nve",
          R"help(LAMMPS's and LIGGGHTS's fix nve, for their scripts: on sph's particles, which are
all SPH particles, it is fix nve/sph (help fix nve/sph): x and v by velocity Verlet, rho
with fix sph/density/continuity and e where a pair term gives de/dt, as LIGGGHTS integrates
an SPH scene with nve and its density fix. It prints a NOTE saying so.

Example (LIGGGHTS's SPH tutorial):
  fix integr all nve)help",
          run};
}

}  // namespace sph::commands
