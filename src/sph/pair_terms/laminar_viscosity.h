#pragma once
#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_lane.h"

namespace sph::pair_loop {

// Morris, Fox & Zhu (1997) eq. (8): ν (ρa + ρb)/(ρa ρb) x_ab·∇_a W_ab/(r² + 0.01 h²) v_ab.
struct LaminarViscosityTerm {
  double nu, eta2;  // ν = 0 when off (generic loop only)
  template <typename Data>
  explicit LaminarViscosityTerm(const Data& d)
      : nu(d.on(kLaminar) ? d.nu : 0.0), eta2(0.01 * d.h * d.h) {}
  void scalar(PairLane&) const {}
  [[gnu::always_inline]] void rates(PairLane& l) const {
    const double v = nu * (l.rhoA + l.rhoB) / (l.rhoA * l.rhoB) * l.F * l.r2 / (l.r2 + eta2);
    l.s0 += v * l.dv0, l.s1 += v * l.dv1, l.s2 += v * l.dv2;
  }
};

}  // namespace sph::pair_loop
