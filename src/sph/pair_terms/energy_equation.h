#pragma once
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// de_a/dt = Σ_b m_b (P_a/ρ_a² + Π_ab/2) v_ab·∇_a W_ab: the pressure work is P_a/ρ_a² times the
// particle's own dρ_a/dt (first law de = P/ρ² dρ; Monaghan 1992; Price 2012, J. Comput. Phys.
// 231:759, from the Lagrangian), so e_a changes in proportion to itself and stays positive.
// The average (P_a/ρ_a² + P_b/ρ_b²)/2 conserves the same total energy but lets a cold particle
// beside a hot one lose energy to its neighbour's pressure and go negative
// (share/validation/strong_shock: p < 0 within 7 steps). Stored only when on.
struct EnergyTerm {
  template <typename Data>
  explicit EnergyTerm(const Data&) {}
  void scalar(PairLane&) const {}
  [[gnu::always_inline]] void rates(PairLane& l) const {
    const double work = l.F * l.vr;
    l.energyA = (l.prA + 0.5 * l.Pi) * work, l.energyB = (l.prB + 0.5 * l.Pi) * work;
  }
};

}  // namespace sph::pair_loop
