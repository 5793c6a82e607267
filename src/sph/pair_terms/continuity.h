#pragma once
#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab (Monaghan 1992): the symmetric piece F v_ab·x_ab.
struct ContinuityTerm {
  double on;  // 1, or 0 when off (generic loop only)
  template <typename Data>
  explicit ContinuityTerm(const Data& d) : on(d.on(kContinuity) ? 1.0 : 0.0) {}
  void scalar(PairLane&) const {}
  [[gnu::always_inline]] void rates(PairLane& l) const { l.continuity = on * l.F * l.vr; }
};

}  // namespace sph::pair_loop
