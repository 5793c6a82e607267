// region ID sphere X Y Z R [units box|lattice] [side in|out]
#include "domain/region_sphere.h"

#include <memory>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  const Vec3 centre(args.real(3, "X, the centre's x (a number)"),
                    args.real(4, "Y, the centre's y (a number)"),
                    args.real(5, "Z, the centre's z (a number)"));
  const double radius = args.positiveReal(6, "R, the radius (> 0)");
  const RegionOptions o = regionOptions(args, 7);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  SphereParams p;
  p.centre = centre.cwiseProduct(scale);
  p.radius = radius * scale.x();
  p.sideIn = o.sideIn;
  session.system().regions[args[1]] = std::make_shared<SphereRegion>(p);
}
}  // namespace

Entry regionSphereEntry() {
  return {EntryKind::RegionStyle,
          "sphere",
          "a sphere (a disc in 2D)",
          "region ID sphere X Y Z R [units box|lattice] [side in|out]",
          R"help(The sphere of radius R around (X, Y, Z), its surface included; in 2D, with Z = 0,
a disc in the x-y plane. In lattice units (the default) X, Y, Z are multiplied by the
lattice's unit cell along their axes and R by the cell's x length, as in LAMMPS.

Examples:
  region drop sphere 10 10 0 4
  region hole sphere 0.005 0.005 0 0.001 units box side out)help",
          run};
}

}  // namespace sph::commands
