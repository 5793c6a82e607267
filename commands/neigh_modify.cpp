// neigh_modify every N delay M check yes|no
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "every N, delay M and/or check yes|no");
  NeighborSettings settings = session.system().neighbor;
  for (size_t i = 1; i < args.size(); i += 2) {
    const size_t key = args.choice(i, {"every", "delay", "check"}, "every, delay or check");
    if (key == 0)
      settings.every = static_cast<int>(args.positiveInteger(i + 1, "N after every (> 0)"));
    if (key == 1)
      settings.delay = static_cast<int>(args.nonNegativeInteger(i + 1, "M after delay (>= 0)"));
    if (key == 2) settings.check = args.choice(i + 1, {"yes", "no"}, "yes or no after check") == 0;
  }
  session.system().neighbor = settings;
}
}  // namespace

Entry neighModifyEntry() {
  return {EntryKind::Command,
          "neigh_modify",
          "when to rebuild neighbour lists",
          "neigh_modify [every N] [delay M] [check yes|no]",
          R"help(Neighbour lists are considered for a rebuild every N steps (default 1), not before
M steps since the last build (default 0); with check yes (default) they are rebuilt only
when some particle has moved more than half the skin, with check no always when considered.

LAMMPS's defaults are the same. Its other keywords (one, page, exclude, binsize,
include, once, cluster) size or filter its own lists and are refused here with an error.

Example:
  neigh_modify every 1 delay 0 check yes)help",
          run};
}

}  // namespace sph::commands
