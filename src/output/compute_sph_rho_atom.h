#pragma once
#include <string>
#include <vector>

#include "output/compute.h"

namespace sph {

// `compute ID G sph/rho/atom`: the density rho (kg/m^3) of every owned particle, 0 outside the
// group (LIGGGHTS-PFM's compute meso_rho/atom).
class ComputeSphRhoAtom : public Compute {
 public:
  using Compute::Compute;
  std::string style() const override { return "sph/rho/atom"; }
  std::string describe() const override;
  bool perParticle() const override { return true; }
  // Per-particle only: throws RunError.
  double scalar(const System& system) const override;
  std::vector<double> values(const System& system) const override;
};

}  // namespace sph
