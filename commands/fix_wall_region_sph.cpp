// fix ID GROUP wall/region/sph REGION R0 D
#include <fmt/format.h>

#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_walls.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 3, 3, "REGION R0 D after wall/region/sph");
  const auto& regions = session.system().regions;
  const auto region = regions.find(args[4]);
  if (region == regions.end()) args.fail(4, "the ID of an existing region");
  WallRepulsion wall{args.positiveReal(5, "R0, the range of the wall in m (> 0)"),
                     args.positiveReal(6, "D, the strength in m^2/s^2 (> 0)")};
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixWallRegionSph>(t.id, t.group, t.groupBit, args[4],
                                                         region->second, wall));
}
}  // namespace

Entry fixWallRegionSphEntry() {
  return {EntryKind::FixStyle,
          "wall/region/sph",
          "repulsive walls on a region's surface",
          "fix ID GROUP wall/region/sph REGION R0 D",
          R"help(The repulsion of wall/sph from the surface of REGION: a particle inside the
region closer than R0 to its surface is pushed back into it with
  a = D ((R0/r)^4 - (R0/r)^2) / r
per unit mass along the surface normal. Use `side out` on the region for an obstacle that
particles stay outside of. LIGGGHTS's fix wall/region/sph pushes with the force
D ((R0/r)^4 - (R0/r)^2) in N and adds the pressure of a mirror particle; sph has the
repulsion alone.

Example:
  region tank block 0 1 0 1 INF INF units box
  fix walls all wall/region/sph tank 0.002 50)help",
          run};
}

}  // namespace sph::commands
