#include "domain/region_block.h"

#include <algorithm>
#include <limits>

namespace sph {

bool BlockRegion::insideShape(const Vec3& x) const {
  for (int d = 0; d < 3; ++d) {
    if (x[d] < p_.lo[d] || x[d] > p_.hi[d]) return false;
  }
  return true;
}

// Inside: every face nearer than cutoff (as LAMMPS's RegBlock::surface_interior). Outside:
// the nearest point of the block, found by clamping x to it.
std::vector<SurfaceContact> BlockRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const int faces = p_.planar ? 2 : 3;
  if (insideShape(x)) {
    for (int d = 0; d < faces; ++d) {
      const double below = x[d] - p_.lo[d], above = p_.hi[d] - x[d];
      if (below < cutoff) out.push_back({below, Vec3::Unit(d)});
      if (above < cutoff) out.push_back({above, -Vec3::Unit(d)});
    }
    return out;
  }
  Vec3 nearest = x;
  for (int d = 0; d < faces; ++d) nearest[d] = std::clamp(x[d], p_.lo[d], p_.hi[d]);
  const Vec3 delta = x - nearest;
  const double distance = delta.norm();
  if (distance > 0.0 && distance < cutoff) out.push_back({distance, delta / distance});
  return out;
}

void BlockRegion::bounds(Vec3& lo, Vec3& hi) const {
  if (p_.sideIn) {
    lo = p_.lo, hi = p_.hi;
  } else {
    hi = Vec3::Constant(std::numeric_limits<double>::infinity());
    lo = -hi;
  }
}

}  // namespace sph
