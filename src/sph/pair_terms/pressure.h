#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// The pressure force −m_b (P_a/ρ_a² + P_b/ρ_b²) ∇_a W_ab (Monaghan 1992 eq. 3.3). Every scene
// of pair_style sph has it; LAMMPS's styles without a fluid (sph/heatconduction, sph/rhosum
// alone) compute no force at all, so their loops leave the momentum equation out. The loop
// adds it itself (PairTerms::pieces), first, so that the sums keep their order.
struct PressureTerm : PairTermBase {
  static constexpr const char* kName = "pressure";
  static constexpr TermWrites kWrites{.momentum = true};
  static bool active(const PairTermSource& s) { return !s.pair.lammps || s.pair.lammps->eos; }
  // 1, or 0 when off (the generic loop multiplies P/ρ² by it).
  double weight;
  PressureTerm(const PairTermSource&, bool on) : weight(on ? 1.0 : 0.0) {}
};

}  // namespace sph::pair_loop
