#pragma once
#include <memory>
#include <string>
#include <vector>

#include "particles/particles.h"

namespace sph {

// A point of a region's surface near a particle: `distance` from the particle to the
// surface, `normal` the unit vector from the surface towards the particle (into the
// region's interior). Used by fix wall/region/sph.
struct SurfaceContact {
  double distance = 0.0;
  Vec3 normal = Vec3::Zero();
};

// A geometric region, in metres (the command converts lattice units). `side out` inverts
// contains() and the interior used by contacts().
class Region {
 public:
  virtual ~Region() = default;
  virtual std::string style() const = 0;
  // True when x is in the region (for side in), or outside it (side out).
  virtual bool contains(const Vec3& x) const = 0;
  // Surface points within `cutoff` of x, for x in the region's interior (as contains()).
  virtual std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const = 0;
  // An axis-aligned box that holds every point of the interior (may be infinite: ±inf), so
  // create_atoms knows where to look.
  virtual void bounds(Vec3& lo, Vec3& hi) const = 0;
};

using RegionPtr = std::shared_ptr<const Region>;

}  // namespace sph
