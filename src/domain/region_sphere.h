#pragma once
#include "domain/region.h"

namespace sph {

// A sphere (a disc in the z = 0 plane of a 2D scene when its centre has z = 0), in metres.
struct SphereParams {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
  bool sideIn = true;
};

// LAMMPS's region sphere; contains() is inclusive. contacts() follows the convention of
// BlockRegion (either side of the surface, normal from the surface towards x): the one
// nearest point of the sphere's surface, none at the centre itself.
class SphereRegion : public Region {
 public:
  explicit SphereRegion(const SphereParams& params) : p_(params) {}
  std::string style() const override { return "sphere"; }
  bool contains(const Vec3& x) const override { return insideShape(x) == p_.sideIn; }
  std::vector<SurfaceContact> contacts(const Vec3& x, double cutoff) const override;
  void bounds(Vec3& lo, Vec3& hi) const override;

  const SphereParams& params() const { return p_; }
  bool insideShape(const Vec3& x) const;

 private:
  SphereParams p_;
};

}  // namespace sph
