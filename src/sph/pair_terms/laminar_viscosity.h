#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Morris, Fox & Zhu (1997) eq. (8): ν (ρa + ρb)/(ρa ρb) x_ab·∇_a W_ab/(r² + 0.01 h²) v_ab.
// Lammps (LaminarViscosity::lammpsForm, LAMMPS's sph/taitwater/morris): 2 μ/(ρa ρb) F v_ab,
// and in the energy equation its heating −μ/(ρa ρb) F |v_ab|² on each side; a term of its
// own, so that Morris's form keeps its operations.
template <bool Lammps>
struct LaminarViscosityTermOf : PairTermBase {
  static constexpr const char* kName = Lammps ? "laminarVisc (LAMMPS morris)" : "laminarVisc";
  static constexpr TermReads kReads{.velocity = true};
  static constexpr TermWrites kWrites{.momentum = true};
  static bool active(const PairTermSource& s) {
    return s.pair.laminarVisc.has_value() && s.pair.laminarVisc->lammpsForm == Lammps;
  }

  double nu, eta2;  // ν, or μ in LAMMPS's form; 0 when off
  LaminarViscosityTermOf(const PairTermSource& s, bool on)
      : nu(on ? s.pair.laminarVisc->nu : 0.0), eta2(0.01 * s.pair.h * s.pair.h) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    if constexpr (Lammps) {
      const double v = 2.0 * nu / (l.rhoA * l.rhoB) * l.F;
      l.s0 += v * l.dv0, l.s1 += v * l.dv1, l.s2 += v * l.dv2;
      const double heating = -0.5 * v * (l.dv0 * l.dv0 + l.dv1 * l.dv1 + l.dv2 * l.dv2);
      l.energyA += heating, l.energyB += heating;
    } else {
      const double v = nu * (l.rhoA + l.rhoB) / (l.rhoA * l.rhoB) * l.F * l.r2 / (l.r2 + eta2);
      l.s0 += v * l.dv0, l.s1 += v * l.dv1, l.s2 += v * l.dv2;
    }
  }
};

using LaminarViscosityTerm = LaminarViscosityTermOf<false>;
using LammpsLaminarViscosityTerm = LaminarViscosityTermOf<true>;

}  // namespace sph::pair_loop
