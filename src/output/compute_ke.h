#pragma once
#include <string>
#include <vector>

#include "state/compute.h"

namespace sph {

// `compute ID G ke`: the kinetic energy sum m v^2 / 2 of the group's particles (J), as
// LAMMPS's compute ke; extensive (thermo_modify norm yes divides it by the particles).
class ComputeKe : public Compute {
 public:
  using Compute::Compute;
  std::string style() const override { return "ke"; }
  std::string describe() const override;
  bool perParticle() const override { return false; }
  bool extensive() const override { return true; }
  double scalar(const System& system) const override;
  // Not per-particle: throws RunError.
  std::vector<double> values(const System& system) const override;
};

}  // namespace sph
