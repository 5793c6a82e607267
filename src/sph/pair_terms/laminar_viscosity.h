#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Morris, Fox & Zhu (1997) eq. (8): ν (ρa + ρb)/(ρa ρb) x_ab·∇_a W_ab/(r² + 0.01 h²) v_ab.
struct LaminarViscosityTerm : PairTermBase {
  static constexpr const char* kName = "laminarVisc";
  static constexpr TermReads kReads{.velocity = true};
  static bool active(const PairTermSource& s) { return s.pair.laminarVisc.has_value(); }

  double nu, eta2;  // ν = 0 when off
  LaminarViscosityTerm(const PairTermSource& s, bool on)
      : nu(on ? s.pair.laminarVisc->nu : 0.0), eta2(0.01 * s.pair.h * s.pair.h) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    const double v = nu * (l.rhoA + l.rhoB) / (l.rhoA * l.rhoB) * l.F * l.r2 / (l.r2 + eta2);
    l.s0 += v * l.dv0, l.s1 += v * l.dv1, l.s2 += v * l.dv2;
  }
};

}  // namespace sph::pair_loop
