#include "domain/region_intersect.h"

#include <limits>

namespace sph {

bool IntersectRegion::insideShape(const Vec3& x) const {
  for (const auto& m : p_.members) {
    if (!m->contains(x)) return false;
  }
  return !p_.members.empty();
}

std::vector<SurfaceContact> IntersectRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const bool inside = insideShape(x);
  for (size_t i = 0; i < p_.members.size(); ++i) {
    if (!inside && p_.members[i]->contains(x)) continue;
    for (const SurfaceContact& c : p_.members[i]->contacts(x, cutoff)) {
      const Vec3 surface = x - c.distance * c.normal;
      bool onSurface = true;
      for (size_t j = 0; j < p_.members.size() && onSurface; ++j) {
        onSurface = j == i || p_.members[j]->contains(surface);
      }
      if (onSurface) out.push_back(c);
    }
  }
  return out;
}

// The overlap of the members' boxes (everything for side out).
void IntersectRegion::bounds(Vec3& lo, Vec3& hi) const {
  const double inf = std::numeric_limits<double>::infinity();
  hi = Vec3::Constant(inf), lo = -hi;
  if (!p_.sideIn) return;
  for (const auto& m : p_.members) {
    Vec3 mlo, mhi;
    m->bounds(mlo, mhi);
    lo = lo.cwiseMax(mlo), hi = hi.cwiseMin(mhi);
  }
}

}  // namespace sph
