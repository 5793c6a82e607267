#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab (Monaghan 1992): the symmetric piece F v_ab·x_ab (F v_ab·g
// with the kernel gradient correction, GradientCorrectionTerm).
struct ContinuityTerm : PairTermBase {
  static constexpr const char* kName = "continuity";
  static constexpr TermReads kReads{.velocity = true};
  static constexpr TermWrites kWrites{.densityByMass = true};
  static bool active(const PairTermSource& s) { return s.config.continuity; }

  double on;  // 1, or 0 when off: a select rather than a factor, to spare a multiplication
  ContinuityTerm(const PairTermSource&, bool active) : on(active ? 1.0 : 0.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    l.densityByMass = on > 0.0 ? l.F * l.vg : 0.0;
  }
};

}  // namespace sph::pair_loop
