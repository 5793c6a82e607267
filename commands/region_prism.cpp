// region ID prism XLO XHI YLO YHI ZLO ZHI XY XZ YZ [units box|lattice] [side in|out]
#include "domain/region_prism.h"

#include <cmath>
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
  bounds.requireOrdered(args, bounds.value, true, true);
  const double xy = args.real(9, "XY, the tilt factor (a number)");
  const double xz = args.real(10, "XZ, the tilt factor (a number)");
  const double yz = args.real(11, "YZ, the tilt factor (a number)");
  const RegionOptions o = regionOptions(args, 12);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  const std::array<double, 6> value = bounds.inMetres(session, args, scale);
  bounds.requireOrdered(args, value, false, true);
  const bool finiteY = std::isfinite(value[2]) && std::isfinite(value[3]);
  const bool finiteZ = std::isfinite(value[4]) && std::isfinite(value[5]);
  if (xy != 0.0 && !finiteY) args.failWith(9, "a non-zero XY tilt needs finite YLO and YHI");
  if (xz != 0.0 && !finiteZ) args.failWith(10, "a non-zero XZ tilt needs finite ZLO and ZHI");
  if (yz != 0.0 && !finiteZ) args.failWith(11, "a non-zero YZ tilt needs finite ZLO and ZHI");
  const bool planar = session.system().dimension == 2;
  if (planar && xz != 0.0) args.fail(10, "XZ = 0 in 2D");
  if (planar && yz != 0.0) args.fail(11, "YZ = 0 in 2D");
  PrismParams p;
  for (int d = 0; d < 3; ++d) p.lo[d] = value[2 * d], p.hi[d] = value[2 * d + 1];
  p.xy = xy * scale.x(), p.xz = xz * scale.x(), p.yz = yz * scale.y();
  p.sideIn = o.sideIn;
  p.planar = planar;
  session.system().regions[args[1]] = std::make_shared<PrismRegion>(p);
}
}  // namespace

Entry regionPrismEntry() {
  return {EntryKind::RegionStyle,
          "prism",
          "a parallelepiped (LAMMPS prism)",
          "region ID prism XLO XHI YLO YHI ZLO ZHI XY XZ YZ [units box|lattice] [side in|out]",
          R"help(LAMMPS's prism: the block XLO..XHI, YLO..YHI, ZLO..ZHI sheared by the tilt
factors XY, XZ, YZ, so that its edges from (XLO, YLO, ZLO) are
  a = (XHI-XLO, 0, 0),  b = (XY, YHI-YLO, 0),  c = (XZ, YZ, ZHI-ZLO).
Bounds may be INF or -INF except along an extent a non-zero tilt shears (XY needs finite
y bounds, XZ and YZ finite z bounds). In lattice units (the default) XLO XHI XY XZ are
multiplied by the cell's x length, YLO YHI YZ by its y length, ZLO ZHI by its z length.
In 2D XZ and YZ must be 0. create_box does not take a prism (no triclinic boxes).

Examples:
  region ramp prism 0 10 0 5 -0.5 0.5 5 0 0
  region slab prism 0 0.01 0 0.01 0 0.01 0.002 0 0 units box)help",
          run};
}

}  // namespace sph::commands
