#pragma once
#include <vector>

#include "domain/region.h"

namespace sph {

// The intersection of other regions (each with its own side), as defined when it was made.
struct IntersectParams {
  std::vector<RegionPtr> members;
  bool sideIn = true;
};

// LAMMPS's region intersect: x is in it when it is in every member. contacts() follows the
// convention of BlockRegion (either side, normal from the surface towards x) and LAMMPS's
// RegIntersect: for x in the intersection, the contacts of every member; for x outside it,
// those of the members that do not hold x; in both cases only those whose surface point is
// inside every other member, i.e. on the intersection's own surface. Approximation: near an
// edge where two members meet, the outside point sees each face that passes the test, not
// just the single nearest edge point.
class IntersectRegion : public Region {
 public:
  explicit IntersectRegion(IntersectParams params) : p_(std::move(params)) {}
  std::string style() const override { return "intersect"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const IntersectParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  IntersectParams p_;
};

}  // namespace sph
