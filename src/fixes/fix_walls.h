#pragma once
#include <optional>

#include "domain/region.h"
#include "state/fix.h"

namespace sph {

// Monaghan-type repulsive wall (Monaghan 1994, with the exponents 4 and 2 of LIGGGHTS-PFM's
// fix wall/sph): a particle at distance r < r0 from the wall is pushed away along the normal
// with acceleration D ((r0/r)^4 − (r0/r)^2)/r; D in m²/s² (of order g H or c²).
struct WallRepulsion {
  double r0 = 0.0;
  double D = 0.0;
  // The acceleration magnitude at distance r (r is clamped to 0.05 r0 so that a particle at
  // the wall is pushed hard but finitely).
  double acceleration(double r) const;
};

// fix wall/sph xplane|yplane|zplane LO|NULL HI|NULL R0 D. As LIGGGHTS's fix wall/sph, the
// nearer plane pushes a particle within r0 of it away on the particle's own side: a plane
// between two bodies of fluid holds both back (the dam of LIGGGHTS's SPH tutorial), and one
// that a particle has passed pushes it on.
class FixWallSph : public Fix {
 public:
  FixWallSph(std::string id, std::string group, std::uint32_t bit, int axis,
             std::optional<double> lo, std::optional<double> hi, WallRepulsion wall)
      : Fix(std::move(id), std::move(group), bit), axis_(axis), lo_(lo), hi_(hi), wall_(wall) {}
  std::string style() const override { return "wall/sph"; }
  std::string describe() const override;
  void postForce(RunContext& context) override;

 private:
  int axis_;
  std::optional<double> lo_, hi_;
  WallRepulsion wall_;
};

// fix wall/region/sph REGION R0 D: the same repulsion from every surface of a region within
// r0 of a particle inside it.
class FixWallRegionSph : public Fix {
 public:
  FixWallRegionSph(std::string id, std::string group, std::uint32_t bit, std::string regionId,
                   RegionPtr region, WallRepulsion wall)
      : Fix(std::move(id), std::move(group), bit),
        regionId_(std::move(regionId)),
        region_(std::move(region)),
        wall_(wall) {}
  std::string style() const override { return "wall/region/sph"; }
  std::string describe() const override;
  void postForce(RunContext& context) override;

 private:
  std::string regionId_;
  RegionPtr region_;
  WallRepulsion wall_;
};

}  // namespace sph
