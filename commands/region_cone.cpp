// region ID cone x|y|z C1 C2 RADLO RADHI LO HI [units box|lattice] [side in|out]
#include "domain/region_cone.h"

#include <memory>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  const RegionAxis a = regionAxis(args, 3);
  const bool planar = session.system().dimension == 2;
  if (planar && a.axis == 2) {
    args.fail(3, "the axis x or y in 2D (a z cone has no extent in the x-y plane)");
  }
  if (planar && a.c2 != 0.0) args.fail(5, "C2 = 0 in 2D (the centre's z)");
  const double radLo = args.nonNegativeReal(6, "RADLO, the radius at LO (>= 0)");
  const double radHi = args.nonNegativeReal(7, "RADHI, the radius at HI (>= 0)");
  if (radLo == 0.0 && radHi == 0.0) args.fail(7, "RADLO or RADHI > 0");
  const double lo = args.real(8, "LO, where the cone starts along the axis (a number)");
  const double hi = args.real(9, "HI, where the cone ends along the axis (a number)");
  if (lo >= hi) args.fail(9, "HI > LO");
  const RegionOptions o = regionOptions(args, 10);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  ConeParams p;
  p.axis = a.axis;
  p.c1 = a.c1 * scale[a.across1];
  p.c2 = a.c2 * scale[a.across2];
  p.radLo = radLo * scale[a.across1];
  p.radHi = radHi * scale[a.across1];
  p.lo = lo * scale[a.axis];
  p.hi = hi * scale[a.axis];
  p.sideIn = o.sideIn;
  session.system().regions[args[1]] = std::make_shared<ConeRegion>(p);
}
}  // namespace

Entry regionConeEntry() {
  return {EntryKind::RegionStyle,
          "cone",
          "a truncated cone along x, y or z",
          "region ID cone x|y|z C1 C2 RADLO RADHI LO HI [units box|lattice] [side in|out]",
          R"help(The cone along the axis x, y or z from LO to HI along it, whose radius goes
linearly from RADLO at LO to RADHI at HI (one of them may be 0, a pointed cone), surface
included. C1 C2 is the centre in the other two axes, in order: y z for an x axis, x z for y,
x y for z. In lattice units (the default) each value is multiplied by the unit cell along its
axis, the radii by the cell along C1's axis, as in LAMMPS. LO and HI must be numbers: unlike
LAMMPS, sph takes no INF or EDGE for a cone, whose radius would then be undefined.

In 2D the axis is x or y and C2 (the centre's z) is 0: the cone is a trapezoid in the x-y
plane, and its slanted sides and ends are surfaces for fix wall/region/sph.

Examples:
  region hopper cone z 0 0 1 10 0 20
  region nozzle cone x 0.05 0 0.02 0.005 0 0.1 units box)help",
          run};
}

}  // namespace sph::commands
