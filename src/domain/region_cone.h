#pragma once
#include "domain/region.h"

namespace sph {

// A truncated circular cone along axis x (0), y (1) or z (2), in metres: the centre (c1, c2)
// in the other two axes in order (y z for x, x z for y, x y for z), the radius radLo at lo
// and radHi at hi along the axis, varying linearly between (one of them may be 0: a point).
struct ConeParams {
  int axis = 2;
  double c1 = 0.0, c2 = 0.0;
  double radLo = 0.0, radHi = 0.0;
  double lo = 0.0, hi = 0.0;
  bool sideIn = true;
};

// LAMMPS's region cone; contains() is inclusive. contacts() follows the convention of
// BlockRegion (either side of the surface, normal from the surface towards x): inside, the
// slanted surface and each end cap nearer than cutoff; outside, the nearest point of the
// cone. Each is found in the half-plane through the axis and x (distance from the axis,
// position along it), where the cone is a trapezoid.
class ConeRegion : public Region {
 public:
  explicit ConeRegion(const ConeParams& params);
  std::string style() const override { return "cone"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const ConeParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;
  // The radius at `along` (lo <= along <= hi).
  double radiusAt(double along) const;

 private:
  ConeParams p_;
  int a1_, a2_;  // the two axes across the cone
};

}  // namespace sph
