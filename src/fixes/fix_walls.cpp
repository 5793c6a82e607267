#include "fixes/fix_walls.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "state/run_context.h"

namespace sph {

double WallRepulsion::acceleration(double r) const {
  if (r >= r0) return 0.0;
  r = std::max(r, 0.05 * r0);
  const double s2 = (r0 / r) * (r0 / r);
  return D * (s2 * s2 - s2) / r;
}

std::string FixWallSph::describe() const {
  const auto text = [](const std::optional<double>& c) {
    return c ? fmt::format("{}", *c) : std::string("NULL");
  };
  return fmt::format("wall/sph {}plane {} {} r0 = {} m, D = {} m^2/s^2", "xyz"[axis_], text(lo_),
                     text(hi_), wall_.r0, wall_.D);
}

void FixWallSph::postForce(RunContext& context) {
  constexpr double kFar = std::numeric_limits<double>::infinity();  // a NULL plane
  Particles& P = context.system.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    const double x = P.x[i][axis_];
    const double aboveLo = lo_ ? x - *lo_ : kFar, belowHi = hi_ ? *hi_ - x : kFar;
    // The signed distance from the nearer plane, positive on its side towards +axis.
    const double d = aboveLo < belowHi ? aboveLo : -belowHi;
    if (d == 0.0) continue;  // on the plane: no side to push it to
    P.f[i][axis_] += std::copysign(P.mass[i] * wall_.acceleration(std::abs(d)), d);
  }
}

std::string FixWallRegionSph::describe() const {
  return fmt::format("wall/region/sph {} r0 = {} m, D = {} m^2/s^2", regionId_, wall_.r0, wall_.D);
}

void FixWallRegionSph::postForce(RunContext& context) {
  Particles& P = context.system.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit()) || !region_->contains(P.x[i])) continue;
    for (const SurfaceContact& contact : region_->contacts(P.x[i], wall_.r0)) {
      P.f[i] += P.mass[i] * wall_.acceleration(contact.distance) * contact.normal;
    }
  }
}

}  // namespace sph
