#pragma once
#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// Monaghan (2000) eq. (3.13): (R_a + R_b) f^n with f = W(r)/W(Δp), n = 4, in the momentum
// equation's scalar. R is Monaghan's ε |P|/ρ² where P < 0 (PairArrays::tensileR).
template <typename Kernel>
struct TensileCorrectionTerm {
  Kernel kernel;
  double invWdp;  // 1/W(Δp); 0 when off (generic loop only)
  template <typename Data>
  explicit TensileCorrectionTerm(const Data& d)
      : kernel(d.h), invWdp(d.on(kTensCorr) ? d.invWdp : 0.0) {}
  [[gnu::always_inline]] void scalar(PairLane& l) const {
    // A select, not F = 0 alone: W's polynomial far outside 2h (padding entries) overflows to
    // inf, and 0·inf.
    const double w = kernel.WInside(l.r) * invWdp;
    const double f = l.inside ? w : 0.0;
    const double fSquared = f * f;
    l.scalar += (l.RA + l.RB) * fSquared * fSquared;
  }
  void rates(PairLane&) const {}
};

}  // namespace sph::pair_loop
