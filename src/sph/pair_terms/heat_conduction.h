#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Heat conduction (HeatConduction), an antisymmetric energy exchange: a gets m_b times energyA
// and b m_a times −energyA, so Σ m e is conserved to round-off. With K = D (ρ_a + ρ_b)/(ρ_a ρ_b) F,
//   e diffused (Cleary & Monaghan 1999 eq. 8):  energyA = K (e_a − e_b);
//   LAMMPS's sph/heatconduction:                energyA = K 2 (m_a e_a − m_b e_b)/(m_a + m_b),
// so that m_a de_a/dt = Σ_b 2 m_a m_b/(m_a + m_b) (ρ_a + ρ_b)/(ρ_a ρ_b) D (E_a − E_b) F, E = m e,
// as in LAMMPS. F < 0, so heat flows from the hotter particle.
struct HeatConductionTerm : PairTermBase {
  static constexpr const char* kName = "heatConduction";
  static constexpr TermReads kReads{.internalEnergy = true};
  static constexpr TermWrites kWrites{.energy = true};
  static bool active(const PairTermSource& s) { return s.pair.heatConduction.has_value(); }

  // D, 0 when off; which form as weights 1 and 0, since a select on a bool member keeps GCC
  // from vectorising the loop.
  double D, lammpsForm, specificForm;
  HeatConductionTerm(const PairTermSource& s, bool on)
      : D(on ? s.pair.heatConduction->diffusivity : 0.0),
        lammpsForm(on && s.pair.heatConduction->lammpsForm ? 1.0 : 0.0),
        specificForm(1.0 - lammpsForm) {}
  template <typename Kernel>
  [[gnu::always_inline]] void rates(PairLane& l, const Kernel&) const {
    const double K = D * (l.rhoA + l.rhoB) / (l.rhoA * l.rhoB) * l.F;
    const double ownEnergies = 2.0 * (l.mA * l.eA - l.mB * l.eB) / (l.mA + l.mB);
    const double exchange = K * (lammpsForm * ownEnergies + specificForm * (l.eA - l.eB));
    l.energyA += exchange, l.energyB -= exchange;
  }
};

}  // namespace sph::pair_loop
