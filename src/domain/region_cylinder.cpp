#include "domain/region_cylinder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

CylinderRegion::CylinderRegion(const CylinderParams& params)
    : p_(params),
      a1_(params.axis == 0 ? 1 : 0),
      a2_(params.axis == 2 ? 1 : 2),
      caps_(!(params.planar && params.axis == 2)) {}

bool CylinderRegion::insideShape(const Vec3& x) const {
  const double d1 = x[a1_] - p_.c1, d2 = x[a2_] - p_.c2;
  const double along = x[p_.axis];
  return d1 * d1 + d2 * d2 <= p_.radius * p_.radius && along >= p_.lo && along <= p_.hi;
}

// Inside: the curved surface along the radial direction (none on the axis itself) and each
// finite cap. Outside: the nearest point of the solid cylinder (clamp along the axis, pull in
// to the radius across it).
std::vector<SurfaceContact> CylinderRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const double d1 = x[a1_] - p_.c1, d2 = x[a2_] - p_.c2;
  const double rho = std::sqrt(d1 * d1 + d2 * d2);
  const double along = x[p_.axis];
  if (insideShape(x)) {
    if (rho > 0.0 && p_.radius - rho < cutoff) {
      Vec3 inward = Vec3::Zero();
      inward[a1_] = -d1 / rho, inward[a2_] = -d2 / rho;
      out.push_back({p_.radius - rho, inward});
    }
    if (caps_) {
      if (along - p_.lo < cutoff) out.push_back({along - p_.lo, Vec3::Unit(p_.axis)});
      if (p_.hi - along < cutoff) out.push_back({p_.hi - along, -Vec3::Unit(p_.axis)});
    }
    return out;
  }
  Vec3 nearest = x;
  if (caps_) nearest[p_.axis] = std::clamp(along, p_.lo, p_.hi);
  if (rho > p_.radius) {
    nearest[a1_] = p_.c1 + d1 * p_.radius / rho;
    nearest[a2_] = p_.c2 + d2 * p_.radius / rho;
  }
  const Vec3 delta = x - nearest;
  const double distance = delta.norm();
  if (distance > 0.0 && distance < cutoff) out.push_back({distance, delta / distance});
  return out;
}

void CylinderRegion::bounds(Vec3& lo, Vec3& hi) const {
  hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  lo = -hi;
  if (!p_.sideIn) return;
  lo[a1_] = p_.c1 - p_.radius, hi[a1_] = p_.c1 + p_.radius;
  lo[a2_] = p_.c2 - p_.radius, hi[a2_] = p_.c2 + p_.radius;
  lo[p_.axis] = p_.lo, hi[p_.axis] = p_.hi;
}

}  // namespace sph
