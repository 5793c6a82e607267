#include "fixes/fix_walls.h"

#include <fmt/format.h>

#include <algorithm>

#include "run/run_context.h"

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
  Particles& P = context.system.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    const double x = P.x[i][axis_];
    if (lo_) P.f[i][axis_] += P.mass[i] * wall_.acceleration(x - *lo_);
    if (hi_) P.f[i][axis_] -= P.mass[i] * wall_.acceleration(*hi_ - x);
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
