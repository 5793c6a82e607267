// communicate single|multi [cutoff R] [group G] [vel yes|no]
#include "app/session.h"
#include "commands/commands.h"
#include "commands/ghost_settings.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "single|multi [cutoff R] [group G] [vel yes|no]");
  args.choice(1, {"single", "multi"}, "single or multi");
  checkGhostKeywords(args, 2);
  session.log().note(std::string("communicate: ") + kGhostNote);
}
}  // namespace

Entry communicateEntry() {
  return {EntryKind::Command,
          "communicate",
          "LIGGGHTS's ghost-particle settings; accepted, changes nothing",
          "communicate single|multi [cutoff R] [group G] [vel yes|no]",
          R"help(Accepted so that LIGGGHTS scripts (and those of older LAMMPS) run unchanged; it
changes nothing and prints one NOTE. sph's ghost particles, the images across periodic
boundaries and the copies from other MPI ranks, always carry what the SPH pair loop reads
(positions, velocities, densities, pressures), out to the neighbour cutoff: as single with
vel yes. See comm_modify, LAMMPS's newer name. The words are checked as LIGGGHTS checks them.

Keywords:
  cutoff R       the ghost cutoff (sph takes 2h plus the skin)
  group G        a group whose ghosts alone are kept
  vel yes|no     whether ghosts carry velocities (in sph they always do)

Examples:
  communicate single vel yes)help",
          run};
}

}  // namespace sph::commands
