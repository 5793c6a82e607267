#pragma once
#include "domain/region.h"

namespace sph {

// A circular cylinder along axis x (0), y (1) or z (2), in metres: the centre (c1, c2) in the
// other two axes in order (y z for x, x z for y, x y for z), the radius, and lo..hi along the
// axis (±infinity allowed: an open end has no cap).
struct CylinderParams {
  int axis = 2;
  double c1 = 0.0, c2 = 0.0;
  double radius = 0.0;
  double lo = 0.0, hi = 0.0;
  bool sideIn = true;
  bool planar = false;  // a 2D scene: caps across z are not surfaces (contacts() skips them)
};

// LAMMPS's region cylinder; contains() is inclusive. contacts() follows the convention of
// BlockRegion (either side of the surface, normal from the surface towards x): inside, the
// curved surface and each finite end cap nearer than cutoff; outside, the nearest point of
// the cylinder.
class CylinderRegion : public Region {
 public:
  explicit CylinderRegion(const CylinderParams& params);
  std::string style() const override { return "cylinder"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const CylinderParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  CylinderParams p_;
  int a1_, a2_;  // the two axes across the cylinder
  bool caps_;    // whether the end caps are surfaces
};

}  // namespace sph
