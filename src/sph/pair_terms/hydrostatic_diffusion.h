#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// The hydrostatic correction of δ-SPH (Fourtakas et al. 2019, Comput. Fluids 190:346, their
// density diffusion term): the diffusion acts on ρ_a − ρ_b less the difference a column at rest
// has under gravity, ρ^H_a − ρ^H_b, so that a tank at rest stays at rest. Fourtakas et al. take
// ρ^H from the Tait equation with ρ0 and c0; here it is dρ = dp/c² along the pair at its mean
// state, ρ^H_a − ρ^H_b = ρ̄ g·x_ab / c̄² with ρ̄ = (ρ_a + ρ_b)/2 and c̄ = (c_a + c_b)/2, which
// holds for any equation of state and agrees with theirs to second order in the pair's
// pressure difference. With DensityDiffusionTerm's δ h (c_a + c_b) in front, the piece is
//   −δ h (c_a + c_b) ρ̄ g·x_ab / c̄² F = −4 δ h ρ̄ (g·x_ab) F / (c_a + c_b),
// antisymmetric in a and b like the diffusion itself (a gets V_b times it, b −V_a).
struct HydrostaticDiffusionTerm : PairTermBase {
  static constexpr const char* kName = "density diffusion hydrostatic";
  static constexpr TermReads kReads{.soundSpeed = true, .volume = true};
  static constexpr TermWrites kWrites{.densityByVolume = true};
  static bool active(const PairTermSource& s) {
    return s.config.diffusionDelta.has_value() && s.config.diffusionHydrostatic;
  }

  double g0, g1, g2;  // 2 δ h g (ρ_a + ρ_b) multiplies it: 0 when off
  HydrostaticDiffusionTerm(const PairTermSource& s, bool on)
      : g0(on ? 2.0 * *s.config.diffusionDelta * s.pair.h * s.config.gravity.x() : 0.0),
        g1(on ? 2.0 * *s.config.diffusionDelta * s.pair.h * s.config.gravity.y() : 0.0),
        g2(on ? 2.0 * *s.config.diffusionDelta * s.pair.h * s.config.gravity.z() : 0.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    const double gx = g0 * l.dx0 + g1 * l.dx1 + g2 * l.dx2;
    // Nothing where both sound speeds are 0 (padding, or particles no equation of state
    // reaches), as the diffusion itself gives nothing there.
    const double cSum = l.cA + l.cB;
    const double piece = (l.rhoA + l.rhoB) * gx * l.F / cSum;
    l.densityByVolume -= cSum > 0.0 ? piece : 0.0;
  }
};

}  // namespace sph::pair_loop
