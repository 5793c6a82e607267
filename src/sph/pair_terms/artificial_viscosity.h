#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Monaghan (1992) eq. (4.1)-(4.2), for approaching pairs, with D = r² + η² and μ = h vr/D:
//   Π = (−α c μ + β μ²)/ρ̄ = 2 (linear vr D + quadratic vr²)/(D² (ρa + ρb)).
struct ArtificialViscosityTerm : PairTermBase {
  static constexpr const char* kName = "artVisc";
  static constexpr TermReads kReads{.velocity = true};
  static bool active(const PairTermSource& s) { return s.pair.artVisc.has_value(); }

  double linear, quadratic, eta2;
  // Off: Π = 0 exactly.
  ArtificialViscosityTerm(const PairTermSource& s, bool on)
      : linear(on ? -s.pair.artVisc->alpha * s.pair.artVisc->soundSpeed * s.pair.h : 0.0),
        quadratic(on ? s.pair.artVisc->beta * s.pair.h * s.pair.h : 0.0),
        eta2(on ? s.pair.artVisc->eta2 : 1.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void scalar(PairLane& l, const Kernel&) const {
    const double D = l.r2 + eta2;
    const double candidate =
        2.0 * (linear * l.vr * D + quadratic * l.vr * l.vr) / (D * D * (l.rhoA + l.rhoB));
    l.Pi = l.vr < 0.0 ? candidate : 0.0;
    l.scalar += l.Pi;
  }
};

}  // namespace sph::pair_loop
