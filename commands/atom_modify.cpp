// atom_modify id yes|no | map array|hash|yes | first GROUP | sort NFREQ BINSIZE ...
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "id yes|no, map array|hash|yes, first GROUP or sort NFREQ BINSIZE");
  for (size_t i = 1; i < args.size();) {
    const size_t keyword = args.choice(i, {"id", "map", "first", "sort"}, "id, map, first or sort");
    if (keyword == 0) {
      args.choice(i + 1, {"yes", "no"}, "yes or no after id");
    } else if (keyword == 1) {
      args.choice(i + 1, {"array", "hash", "yes"}, "array, hash or yes after map");
    } else if (keyword == 2) {
      args.word(i + 1, "a group ID after first");
    } else {
      args.nonNegativeInteger(i + 1, "NFREQ, a non-negative integer, after sort");
      args.nonNegativeReal(i + 2, "BINSIZE, a non-negative number, after sort NFREQ");
    }
    i += keyword == 3 ? 3 : 2;
  }
  session.log().note(
      "atom_modify: sph keeps its own map from IDs to particles and sorts the particles by "
      "cell at every neighbour rebuild; nothing changed");
}
}  // namespace

Entry atomModifyEntry() {
  return {EntryKind::Command,
          "atom_modify",
          "LAMMPS's particle map and sort settings; accepted, changes nothing",
          "atom_modify id yes|no | map array|hash|yes | first GROUP | sort NFREQ BINSIZE ...",
          R"help(Accepted so that LAMMPS and LIGGGHTS scripts run unchanged; it changes nothing
and prints one NOTE. sph always keeps particle IDs and its own map from ID to particle, and it
sorts the particles by neighbour cell at every rebuild of the neighbour structure, which is
what makes its pair loop fast; LAMMPS's keywords for these have no effect here. The words are
checked as LAMMPS checks them.

Keywords:
  id yes|no           whether particles have IDs (they always do)
  map array|hash|yes  how IDs map to particles
  first GROUP         a group to keep first in memory
  sort NFREQ BINSIZE  how often and on what grid to sort (sph sorts at every rebuild)

Examples:
  atom_modify map array
  atom_modify map array sort 0 0)help",
          run};
}

}  // namespace sph::commands
