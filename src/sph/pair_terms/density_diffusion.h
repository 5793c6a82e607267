#pragma once
#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// δ-SPH (Molteni & Colagrossi 2009): 2 δ h c̄_ab (ρ_a − ρ_b) F = δ h (c_a + c_b)(ρ_a − ρ_b) F,
// the antisymmetric piece of dρ/dt (a gets V_b times it, b −V_a).
struct DensityDiffusionTerm {
  double deltaH;  // 0 when off (generic loop only)
  template <typename Data>
  explicit DensityDiffusionTerm(const Data& d) : deltaH(d.on(kDiffusion) ? d.delta * d.h : 0.0) {}
  void scalar(PairLane&) const {}
  [[gnu::always_inline]] void rates(PairLane& l) const {
    l.diffusion = deltaH * (l.cA + l.cB) * (l.rhoA - l.rhoB) * l.F;
  }
};

}  // namespace sph::pair_loop
