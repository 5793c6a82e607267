#include "domain/region_union.h"

#include <limits>

namespace sph {

bool UnionRegion::insideShape(const Vec3& x) const {
  for (const auto& m : p_.members) {
    if (m->contains(x)) return true;
  }
  return false;
}

std::vector<SurfaceContact> UnionRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const bool inside = insideShape(x);
  for (size_t i = 0; i < p_.members.size(); ++i) {
    if (inside && !p_.members[i]->contains(x)) continue;
    for (const SurfaceContact& c : p_.members[i]->contacts(x, cutoff)) {
      const Vec3 surface = x - c.distance * c.normal;
      bool buried = false;
      for (size_t j = 0; j < p_.members.size() && !buried; ++j) {
        buried = j != i && p_.members[j]->contains(surface);
      }
      if (!buried) out.push_back(c);
    }
  }
  return out;
}

// The box around all members' boxes (everything for side out).
void UnionRegion::bounds(Vec3& lo, Vec3& hi) const {
  const double inf = std::numeric_limits<double>::infinity();
  if (!p_.sideIn) {
    hi = Vec3::Constant(inf), lo = -hi;
    return;
  }
  lo = Vec3::Constant(inf), hi = -lo;
  for (const auto& m : p_.members) {
    Vec3 mlo, mhi;
    m->bounds(mlo, mhi);
    lo = lo.cwiseMin(mlo), hi = hi.cwiseMax(mhi);
  }
}

}  // namespace sph
