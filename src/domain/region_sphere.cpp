#include "domain/region_sphere.h"

#include <limits>

namespace sph {

bool SphereRegion::insideShape(const Vec3& x) const {
  return (x - p_.centre).squaredNorm() <= p_.radius * p_.radius;
}

// The nearest surface point lies on the ray from the centre through x.
std::vector<SurfaceContact> SphereRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const Vec3 fromCentre = x - p_.centre;
  const double r = fromCentre.norm();
  if (r == 0.0) return out;  // every surface point is equally near: no direction
  const Vec3 outward = fromCentre / r;
  if (r <= p_.radius) {
    if (p_.radius - r < cutoff) out.push_back({p_.radius - r, -outward});
  } else if (r - p_.radius < cutoff) {
    out.push_back({r - p_.radius, outward});
  }
  return out;
}

void SphereRegion::bounds(Vec3& lo, Vec3& hi) const {
  if (p_.sideIn) {
    lo = p_.centre - Vec3::Constant(p_.radius);
    hi = p_.centre + Vec3::Constant(p_.radius);
  } else {
    hi = Vec3::Constant(std::numeric_limits<double>::infinity());
    lo = -hi;
  }
}

}  // namespace sph
