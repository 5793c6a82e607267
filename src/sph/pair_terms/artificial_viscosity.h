#pragma once
#include "sph/pair_terms/pair_term.h"

namespace sph::pair_loop {

// Monaghan (1992) eq. (4.1)-(4.2), for approaching pairs, with D = r² + η² and μ = h vr/D:
//   Π = (−α c̄ μ + β μ²)/ρ̄ = 2 (linear vr D + quadratic vr²)/(D² (ρa + ρb)).
// c̄ is artVisc's CAB, or with LocalSoundSpeed (ArtificialViscosity::localSoundSpeed, LAMMPS's
// sph/idealgas) the mean (c_a + c_b)/2 of the particles' sound speeds: a term of its own, so
// that the usual form reads no sound speeds.
template <bool LocalSoundSpeed>
struct ArtificialViscosityTermOf : PairTermBase {
  static constexpr const char* kName = LocalSoundSpeed ? "artVisc (c_a + c_b)/2" : "artVisc";
  static constexpr TermReads kReads{.velocity = true, .soundSpeed = LocalSoundSpeed};
  static constexpr TermWrites kWrites{.momentum = true};
  static bool active(const PairTermSource& s) {
    return s.pair.artVisc.has_value() && s.pair.artVisc->localSoundSpeed == LocalSoundSpeed;
  }

  double linear, quadratic, eta2;  // linear: −α c H, or −α H/2 to multiply c_a + c_b
  // Off: Π = 0 exactly.
  ArtificialViscosityTermOf(const PairTermSource& s, bool on)
      : linear(on ? -s.pair.artVisc->alpha * s.pair.h *
                        (LocalSoundSpeed ? 0.5 : s.pair.artVisc->soundSpeed)
                  : 0.0),
        quadratic(on ? s.pair.artVisc->beta * s.pair.h * s.pair.h : 0.0),
        eta2(on ? s.pair.artVisc->eta2 : 1.0) {}
  template <typename Kernel>
  [[gnu::always_inline]] void scalar(PairLane& l, const Kernel&) const {
    const double D = l.r2 + eta2;
    const double c = LocalSoundSpeed ? linear * (l.cA + l.cB) : linear;
    // In this order it takes the fewest multiplications (2c and 2β h² fold into constants),
    // which set the pair loop's pace.
    const double candidate =
        l.vr * (2.0 * c * D + 2.0 * quadratic * l.vr) / (D * D * (l.rhoA + l.rhoB));
    // Added, not set: the other form, off, adds an exact zero after this one.
    const double Pi = l.vr < 0.0 ? candidate : 0.0;
    l.Pi += Pi;
    l.scalar += Pi;
  }
};

using ArtificialViscosityTerm = ArtificialViscosityTermOf<false>;
using LocalArtificialViscosityTerm = ArtificialViscosityTermOf<true>;

}  // namespace sph::pair_loop
