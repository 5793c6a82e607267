#pragma once
#include <string>
#include <vector>

#include "output/compute.h"

namespace sph {

// `compute ID G sph/p/atom`: the pressure p (Pa) of every owned particle, 0 outside the group
// (LIGGGHTS-PFM's compute meso_p/atom).
class ComputeSphPAtom : public Compute {
 public:
  using Compute::Compute;
  std::string style() const override { return "sph/p/atom"; }
  std::string describe() const override;
  bool perParticle() const override { return true; }
  // Per-particle only: throws RunError.
  double scalar(const System& system) const override;
  std::vector<double> values(const System& system) const override;
};

}  // namespace sph
