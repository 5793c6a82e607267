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
  const BlockBounds bounds = blockBounds(args, 3);
  // Numbers first, as given (the units' scale keeps their order), then with EDGE resolved.
  bounds.requireOrdered(args, bounds.value, true, false);
  const RegionOptions o = regionOptions(args, 9);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  const std::array<double, 6> value = bounds.inMetres(session, args, scale);
  bounds.requireOrdered(args, value, false, false);
  BlockParams p;
  for (int d = 0; d < 3; ++d) p.lo[d] = value[2 * d], p.hi[d] = value[2 * d + 1];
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
bound means -infinity and in an upper bound +infinity, whatever its sign. EDGE is the box's
face on that side (in metres whatever the units, as in LAMMPS; the box must exist). In
lattice units (the default) each number is multiplied by the lattice's unit cell along its
axis.
In 2D give z bounds that hold z = 0 (e.g. -0.5 0.5, or 0 0.1 as LAMMPS allows);
the z faces are then not surfaces for fix wall/region/sph. create_box needs a block.

Examples:
  region box block 0 40 0 20 -0.5 0.5
  region left block -INF 0.002 INF INF INF INF units box
  region right block 50 EDGE EDGE EDGE EDGE EDGE)help",
          run};
}

}  // namespace sph::commands
