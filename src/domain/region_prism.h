#pragma once
#include <array>

#include "domain/region.h"

namespace sph {

// LAMMPS's prism (a parallelepiped), in metres: the untilted bounds lo..hi and the tilt
// factors xy, xz, yz. Its edges from the corner lo are
//   a = (xhi - xlo, 0, 0),  b = (xy, yhi - ylo, 0),  c = (xz, yz, zhi - zlo).
// Bounds may be ±infinity where no tilt shears along them: xy needs a finite y extent, xz and
// yz a finite z extent (the command checks this).
struct PrismParams {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double xy = 0.0, xz = 0.0, yz = 0.0;
  bool sideIn = true;
  bool planar = false;  // a 2D scene: the z planes are not surfaces (contacts() skips them)
};

// contains() is inclusive. contacts() follows the convention of BlockRegion (either side of
// the surface, normal from the surface towards x): inside, each of the six face planes
// nearer than cutoff (the foot of the perpendicular is not checked against the face's edges:
// exact for blocks and mildly tilted prisms, as LAMMPS); outside, the nearest point of the
// prism, found by Dykstra's alternating projections onto its three slabs.
class PrismRegion : public Region {
 public:
  explicit PrismRegion(const PrismParams& params);
  std::string style() const override { return "prism"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const PrismParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  // The untilted coordinates (x', y', z) of x: x is inside when lo <= them <= hi.
  Vec3 untilted(const Vec3& x) const;

  PrismParams p_;
  double kxy_, kxz_, kyz_;        // tilts per unit length of the sheared extent
  std::array<Vec3, 3> gradient_;  // ∇x', ∇y', ∇z: the (unnormalised) face normals
};

}  // namespace sph
