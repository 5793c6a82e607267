// region ID STYLE ARGS... [units box|lattice] [side in|out]  |  region ID delete
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "commands/style_lookup.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "ID STYLE ARGS... or ID delete");
  const std::string& id = args[1];
  if (!isIdentifier(id)) args.fail(1, "a region ID of letters, digits and _");
  auto& regions = session.system().regions;
  if (args[2] == "delete") {
    args.expectCount(3, 0, 0, "nothing after delete");
    if (!regions.count(id)) args.fail(1, "an existing region ID");
    regions.erase(id);
    return;
  }
  if (regions.count(id)) {
    args.failWith(
        1, fmt::format("region ID '{}' is in use; delete it first (region {} delete)", id, id));
  }
  const Entry& style = findStyle(session, args, EntryKind::RegionStyle, 2);
  runStyle(session, args, style, 2);
}
}  // namespace

Entry regionEntry() {
  return {EntryKind::Command,
          "region",
          "define a geometric region",
          "region ID STYLE ARGS... [units box|lattice] [side in|out] | region ID delete",
          R"help(Defines the region ID (letters, digits and _), used by create_box, create_atoms,
delete_atoms, set, group and fix wall/region/sph. The styles follow this text, and
`help region STYLE` gives a style's ARGS. As in LAMMPS, an ID in use is an error: delete it
first with `region ID delete`.

Keywords (after the style's arguments):
  units lattice   coordinates in lattice units: multiplied by the lattice's unit cell along
                  each axis (the default, as in LAMMPS; needs a lattice)
  units box       coordinates in metres
  side in         the region is the inside of the shape (default)
  side out        the region is everything outside the shape
Bounds of block, cylinder (LO HI) and prism may be INF or -INF: unbounded on that side
(as in LAMMPS the sign does not matter: a lower bound goes to -infinity, an upper one to
+infinity).

Examples:
  region box block 0 40 0 20 -0.5 0.5
  region water block 0 0.01 0 0.02 INF INF units box
  region hole sphere 0.5 0.5 0 0.1 units box side out
  region hole delete)help",
          run};
}

}  // namespace sph::commands
