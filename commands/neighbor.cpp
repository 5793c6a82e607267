// neighbor SKIN bin
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, 2, "SKIN bin");
  const double skin = args.nonNegativeReal(1, "SKIN, the extra list distance in m (>= 0)");
  args.choice(2, {"bin"}, "bin (the only neighbour-search style)");
  session.system().neighbor.skin = skin;
}
}  // namespace

Entry neighborEntry() {
  return {EntryKind::Command,
          "neighbor",
          "set the neighbour-list skin",
          "neighbor SKIN bin",
          R"help(Neighbour lists hold every pair closer than the kernel support 2h plus SKIN
(metres), so they stay valid until some particle has moved SKIN/2 (see neigh_modify).
Larger skins rebuild less often but visit more pairs. The default is 0.1 of the support 2h
(LAMMPS's si default of 1 mm would be larger than most SPH supports). Particles are binned
in cells of at least the list cutoff and reordered by cell at every rebuild.

Example:
  neighbor 0.0002 bin)help",
          run};
}

}  // namespace sph::commands
