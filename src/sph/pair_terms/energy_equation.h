#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// de_a/dt = Σ_b m_b (P_a/ρ_a² + Π_ab/2) v_ab·∇_a W_ab: the pressure work is P_a/ρ_a² times the
// particle's own dρ_a/dt (first law de = P/ρ² dρ; Monaghan 1992; Price 2012, J. Comput. Phys.
// 231:759, from the Lagrangian), so e_a changes in proportion to itself and stays positive.
// The average (P_a/ρ_a² + P_b/ρ_b²)/2 conserves the same total energy but lets a cold particle
// beside a hot one lose energy to its neighbour's pressure and go negative
// (share/validation/strong_shock: p < 0 within 7 steps). Stored only when on.
struct EnergyTerm : PairTermBase {
  static constexpr const char* kName = "energy";
  static constexpr TermReads kReads{.velocity = true};
  static constexpr TermWrites kWrites{.energy = true};
  static bool active(const PairTermSource& s) { return s.config.energy; }

  double on;  // 1, or 0 when off (the energy shares are sums of terms)
  EnergyTerm(const PairTermSource&, bool active) : on(active ? 1.0 : 0.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    const double work = on * l.F * l.vr;
    l.energyA += (l.prA + 0.5 * l.Pi) * work, l.energyB += (l.prB + 0.5 * l.Pi) * work;
  }
};

}  // namespace sph::pair_loop
