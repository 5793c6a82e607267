// comm_modify [mode single|multi] [cutoff R] [group G] [vel yes|no]
#include "app/session.h"
#include "commands/commands.h"
#include "commands/ghost_settings.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "mode single|multi, cutoff R, group G or vel yes|no");
  checkGhostKeywords(args, 1);
  session.log().note(std::string("comm_modify: ") + kGhostNote);
}
}  // namespace

Entry commModifyEntry() {
  return {EntryKind::Command,
          "comm_modify",
          "LAMMPS's ghost-particle settings; accepted, changes nothing",
          "comm_modify [mode single|multi] [cutoff R] [group G] [vel yes|no]",
          R"help(Accepted so that LAMMPS scripts run unchanged; it changes nothing and prints one
NOTE. sph's ghost particles, the images across periodic boundaries and the copies from other
MPI ranks, always carry what the SPH pair loop reads (positions, velocities, densities,
pressures), out to the neighbour cutoff: as mode single with vel yes. The words are checked as
LAMMPS checks them.

Keywords:
  mode single|multi  one ghost cutoff, or one per type
  cutoff R           the ghost cutoff (sph takes 2h plus the skin)
  group G            a group whose ghosts alone are kept
  vel yes|no         whether ghosts carry velocities (in sph they always do)

Examples:
  comm_modify vel yes
  comm_modify mode single cutoff 0.01)help",
          run};
}

}  // namespace sph::commands
