// region ID block XLO XHI YLO YHI ZLO ZHI [units box|lattice] [side in|out]
#include "domain/region_block.h"

#include <memory>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  const std::array<double, 6> value = blockBounds(args, 3);
  for (size_t d = 0; d < 3; ++d) {
    if (value[2 * d] > value[2 * d + 1]) {
      args.fail(4 + 2 * d, fmt::format("{}HI >= {}LO", "XYZ"[d], "XYZ"[d]));
    }
  }
  const RegionOptions o = regionOptions(args, 9);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  BlockParams p;
  for (int d = 0; d < 3; ++d) {
    p.lo[d] = value[2 * d] * scale[d];
    p.hi[d] = value[2 * d + 1] * scale[d];
  }
  p.sideIn = o.sideIn;
  p.planar = session.system().dimension == 2;
  session.system().regions[args[1]] = std::make_shared<BlockRegion>(p);
}
}  // namespace

Entry regionBlockEntry() {
  return {EntryKind::RegionStyle,
          "block",
          "an axis-aligned box",
          "region ID block XLO XHI YLO YHI ZLO ZHI [units box|lattice] [side in|out]",
          R"help(The block XLO <= x <= XHI, YLO <= y <= YHI, ZLO <= z <= ZHI (faces included).
Each bound may be INF (or -INF): unbounded on that side; as in LAMMPS, INF in a lower
bound means -infinity and in an upper bound +infinity, whatever its sign. In lattice
units (the default) each value is multiplied by the lattice's unit cell along its axis.
In 2D give z bounds around 0 (e.g. -0.5 0.5);
the z faces are then not surfaces for fix wall/region/sph. create_box needs a block.

Examples:
  region box block 0 40 0 20 -0.5 0.5
  region left block -INF 0.002 INF INF INF INF units box)help",
          run};
}

}  // namespace sph::commands
