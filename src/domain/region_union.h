#pragma once
#include <vector>

#include "domain/region.h"

namespace sph {

// The union of other regions (each with its own side), as defined when the union was made.
struct UnionParams {
  std::vector<RegionPtr> members;
  bool sideIn = true;
};

// LAMMPS's region union: x is in the union when it is in any member. contacts() follows the
// convention of BlockRegion (either side, normal from the surface towards x) and LAMMPS's
// RegUnion: for x in the union, the contacts of the members holding x; for x outside it, the
// contacts of every member (seen from outside); in both cases only those whose surface point
// is not inside another member, so surfaces buried in the union do not count. Approximation:
// a member surface the line of sight to which crosses another member is still reported.
class UnionRegion : public Region {
 public:
  explicit UnionRegion(UnionParams params) : p_(std::move(params)) {}
  std::string style() const override { return "union"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const UnionParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  UnionParams p_;
};

}  // namespace sph
