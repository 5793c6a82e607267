#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// δ-SPH (Molteni & Colagrossi 2009): 2 δ h c̄_ab (ρ_a − ρ_b) F = δ h (c_a + c_b)(ρ_a − ρ_b) F,
// the antisymmetric piece of dρ/dt (a gets V_b times it, b −V_a).
struct DensityDiffusionTerm : PairTermBase {
  static constexpr const char* kName = "density diffusion";
  static constexpr TermReads kReads{.soundSpeed = true, .volume = true};
  static constexpr TermWrites kWrites{.densityByVolume = true};
  static bool active(const PairTermSource& s) { return s.config.diffusionDelta.has_value(); }

  double deltaH;  // 0 when off
  DensityDiffusionTerm(const PairTermSource& s, bool on)
      : deltaH(on ? *s.config.diffusionDelta * s.pair.h : 0.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    l.densityByVolume = deltaH * (l.cA + l.cB) * (l.rhoA - l.rhoB) * l.F;
  }
};

}  // namespace sph::pair_loop
