#pragma once
#include <string>
#include <vector>

#include "state/compute.h"

namespace sph {

// `compute ID G sph/integrity/atom`: the kernel sum sum_b (m_b/rho_b) W_ab over the
// neighbours within the support, the particle itself included, with the kernel and H of the
// current pair_style sph. 1 in the bulk of a well-resolved fluid, about 0.5 at a flat free
// surface, lower at corners and for isolated particles; 0 outside the group.
class ComputeSphIntegrityAtom : public Compute {
 public:
  using Compute::Compute;
  std::string style() const override { return "sph/integrity/atom"; }
  std::string describe() const override;
  bool perParticle() const override { return true; }
  // Per-particle only: throws RunError.
  double scalar(const System& system) const override;
  // Throws RunError without a pair_style sph.
  std::vector<double> values(const System& system) const override;
};

}  // namespace sph
