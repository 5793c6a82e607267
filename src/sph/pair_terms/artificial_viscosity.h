#pragma once
#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// Monaghan (1992) eq. (4.1)-(4.2), for approaching pairs, with D = r² + η² and μ = h vr/D:
//   Π = (−α c μ + β μ²)/ρ̄ = 2 (linear vr D + quadratic vr²)/(D² (ρa + ρb)).
struct ArtificialViscosityTerm {
  double linear, quadratic, eta2;
  // Off (only in the generic loop): Π = 0 exactly.
  template <typename Data>
  explicit ArtificialViscosityTerm(const Data& d)
      : linear(d.on(kArtVisc) ? -d.alpha * d.cab * d.h : 0.0),
        quadratic(d.on(kArtVisc) ? d.beta * d.h * d.h : 0.0),
        eta2(d.on(kArtVisc) ? d.eta2 : 1.0) {}
  [[gnu::always_inline]] void scalar(PairLane& l) const {
    const double D = l.r2 + eta2;
    const double candidate =
        2.0 * (linear * l.vr * D + quadratic * l.vr * l.vr) / (D * D * (l.rhoA + l.rhoB));
    l.Pi = l.vr < 0.0 ? candidate : 0.0;
    l.scalar += l.Pi;
  }
  void rates(PairLane&) const {}
};

}  // namespace sph::pair_loop
