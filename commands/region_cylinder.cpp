// region ID cylinder x|y|z C1 C2 R LO HI [units box|lattice] [side in|out]
#include "domain/region_cylinder.h"

#include <memory>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  const RegionAxis a = regionAxis(args, 3);
  const double radius = args.positiveReal(6, "R, the radius (> 0)");
  const double lo = bound(args, 7, true, "LO, a number or INF");
  const double hi = bound(args, 8, false, "HI, a number or INF");
  if (lo > hi) args.fail(8, "HI >= LO");
  const RegionOptions o = regionOptions(args, 9);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  CylinderParams p;
  p.axis = a.axis;
  p.c1 = a.c1 * scale[a.across1];
  p.c2 = a.c2 * scale[a.across2];
  p.radius = radius * scale[a.across1];
  p.lo = lo * scale[a.axis];
  p.hi = hi * scale[a.axis];
  p.sideIn = o.sideIn;
  p.planar = session.system().dimension == 2;
  session.system().regions[args[1]] = std::make_shared<CylinderRegion>(p);
}
}  // namespace

Entry regionCylinderEntry() {
  return {EntryKind::RegionStyle,
          "cylinder",
          "a circular cylinder along x, y or z",
          "region ID cylinder x|y|z C1 C2 R LO HI [units box|lattice] [side in|out]",
          R"help(The cylinder of radius R along the axis x, y or z, from LO to HI along it (INF or
-INF: an open end), surface included. C1 C2 is the centre in the other two axes, in
order: y z for an x axis, x z for y, x y for z. In lattice units (the default) each value is
multiplied by the unit cell along its axis; R by the cell along C1's axis, as in LAMMPS.
In 2D a z cylinder is a disc; its end caps are not surfaces for fix wall/region/sph.

Examples:
  region pipe cylinder z 10 10 4 INF INF
  region post cylinder y 0.01 0 0.002 0 0.005 units box)help",
          run};
}

}  // namespace sph::commands
