#include "domain/region_prism.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

// x' = x - kxy (y - ylo - yz c) - xz c and y' = y - yz c with c = (z - zlo)/lz, written with
// kxy = xy/ly, kxz = xz/lz, kyz = yz/lz (0 for a zero tilt, so infinite extents are fine).
PrismRegion::PrismRegion(const PrismParams& params) : p_(params) {
  const Vec3 length = p_.hi - p_.lo;
  kxy_ = p_.xy != 0.0 ? p_.xy / length.y() : 0.0;
  kxz_ = p_.xz != 0.0 ? p_.xz / length.z() : 0.0;
  kyz_ = p_.yz != 0.0 ? p_.yz / length.z() : 0.0;
  gradient_ = {Vec3(1.0, -kxy_, kxy_ * kyz_ - kxz_), Vec3(0.0, 1.0, -kyz_), Vec3(0.0, 0.0, 1.0)};
}

Vec3 PrismRegion::untilted(const Vec3& x) const {
  const double dz = x.z() - p_.lo.z();
  const double y = x.y() - kyz_ * dz;
  return {x.x() - kxy_ * (y - p_.lo.y()) - kxz_ * dz, y, x.z()};
}

bool PrismRegion::insideShape(const Vec3& x) const {
  const Vec3 u = untilted(x);
  for (int d = 0; d < 3; ++d) {
    if (u[d] < p_.lo[d] || u[d] > p_.hi[d]) return false;
  }
  return true;
}

std::vector<SurfaceContact> PrismRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const int planes = p_.planar ? 2 : 3;
  if (insideShape(x)) {
    const Vec3 u = untilted(x);
    for (int d = 0; d < planes; ++d) {
      const double norm = gradient_[d].norm();
      const double below = (u[d] - p_.lo[d]) / norm, above = (p_.hi[d] - u[d]) / norm;
      if (below < cutoff) out.push_back({below, gradient_[d] / norm});
      if (above < cutoff) out.push_back({above, -gradient_[d] / norm});
    }
    return out;
  }
  // Dykstra's algorithm: the limit of the projections, with corrections, onto each slab
  // lo_d <= u_d <= hi_d is the nearest point of their intersection.
  Vec3 q = x;
  std::array<Vec3, 3> correction{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int iteration = 0; iteration < 500; ++iteration) {
    double change = 0.0;
    for (int d = 0; d < planes; ++d) {
      const Vec3 y = q + correction[d];
      const double value = untilted(y)[d];
      const double target = std::clamp(value, p_.lo[d], p_.hi[d]);
      const Vec3 projected = y + (target - value) / gradient_[d].squaredNorm() * gradient_[d];
      change += (projected - q).norm() + (y - projected - correction[d]).norm();
      correction[d] = y - projected;
      q = projected;
    }
    if (change <= 1e-15 * (1.0 + x.norm())) break;
  }
  const Vec3 delta = x - q;
  const double distance = delta.norm();
  if (distance > 0.0 && distance < cutoff) out.push_back({distance, delta / distance});
  return out;
}

// The box around the eight corners lo + {0,1}a + {0,1}b + {0,1}c.
void PrismRegion::bounds(Vec3& lo, Vec3& hi) const {
  hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  lo = -hi;
  if (!p_.sideIn) return;
  lo = Vec3(p_.lo.x() + std::min(0.0, p_.xy) + std::min(0.0, p_.xz),
            p_.lo.y() + std::min(0.0, p_.yz), p_.lo.z());
  hi = Vec3(p_.hi.x() + std::max(0.0, p_.xy) + std::max(0.0, p_.xz),
            p_.hi.y() + std::max(0.0, p_.yz), p_.hi.z());
}

}  // namespace sph
