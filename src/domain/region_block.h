#pragma once
#include "domain/region.h"

namespace sph {

// An axis-aligned block, in metres; any bound may be ±infinity.
struct BlockParams {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool sideIn = true;   // side in: the interior is the block; side out: everything else
  bool planar = false;  // a 2D scene: the z faces are not surfaces (contacts() skips them)
};

// LAMMPS's region block. contains() is inclusive on the faces, as in LAMMPS.
//
// contacts(x, cutoff), as for every region of sph, answers for a point on either side of the
// surface: the surface points within `cutoff` of x with `normal` from the surface towards x.
// For x in the interior that is the Region contract (normals into the interior); for x on the
// other side it is what union and intersect need of their members (LAMMPS flips a member's
// side for the same purpose). A point inside the block gets one contact per face nearer than
// cutoff; a point outside gets the nearest point of the block.
class BlockRegion : public Region {
 public:
  explicit BlockRegion(const BlockParams& params) : p_(params) {}
  std::string style() const override { return "block"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const BlockParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  BlockParams p_;
};

}  // namespace sph
