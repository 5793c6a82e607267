#pragma once
#include "sph/kernels.h"
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Monaghan (2000) eq. (3.13): (R_a + R_b) f^n with f = W(r)/W(Δp), n = 4, in the momentum
// equation's scalar. R is Monaghan's ε |P|/ρ² where P < 0 (PairArrays::tensileR).
struct TensileCorrectionTerm : PairTermBase {
  static constexpr const char* kName = "tensCorr";
  static constexpr TermReads kReads{.tensileR = true};
  static constexpr TermWrites kWrites{.momentum = true};
  static bool active(const PairTermSource& s) { return s.pair.tensCorr.has_value(); }
  static void configureArrays(PairArrays::Needs& needs, const PairTermSource& s) {
    needs.tensileEpsilon = s.pair.tensCorr ? s.pair.tensCorr->epsilon : 0.0;
  }

  double invWdp;  // 1/W(Δp); 0 when off
  TensileCorrectionTerm(const PairTermSource& s, bool on)
      : invWdp(on ? 1.0 / kernelValue(s.pair.kernel, s.dimension, s.pair.h, s.deltaP) : 0.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void scalar(PairLane& l, const Kernel& kernel) const {
    // A select, not F = 0 alone: W's polynomial far outside 2h (padding entries) overflows to
    // inf, and 0·inf.
    const double w = kernel.WInside(l.r) * invWdp;
    const double f = l.inside ? w : 0.0;
    const double fSquared = f * f;
    l.scalar += (l.RA + l.RB) * fSquared * fSquared;
  }
};

}  // namespace sph::pair_loop
