#pragma once
// What one pair (a, b) of the pair loop carries through its terms, one lane of a vector: the
// geometry, both particles' values that the terms read, and the pieces they add up. Plain
// doubles, so that the loop over lanes vectorises.
namespace sph::pair_loop {

struct PairLane {
  // x_ab, r², r, and F with ∇_a W_ab = F x_ab (0 beyond 2h and in masked lanes: inside false).
  double dx0, dx1, dx2, r2, r, F;
  bool inside;
  // v_ab and v_ab·x_ab (0 where no term reads velocities).
  double dv0 = 0.0, dv1 = 0.0, dv2 = 0.0, vr = 0.0;
  double rhoA, rhoB, prA, prB;  // ρ and P/ρ² of a and b
  double RA = 0.0, RB = 0.0;    // Monaghan's tensile R
  double cA = 0.0, cB = 0.0;    // sound speeds (δ-SPH)
  // Added up by the terms. `scalar` multiplies −F x_ab in the momentum equation (P_a/ρ_a² +
  // P_b/ρ_b² to start with); Pi is the artificial viscosity's Π_ab, which the energy equation
  // reads. The pieces are before the masses (see PairTerms::pieces).
  double scalar, Pi = 0.0;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, continuity = 0.0, diffusion = 0.0, energyA = 0.0,
         energyB = 0.0;
};

// A term that is off: it adds nothing and reads nothing.
struct AbsentTerm {
  template <typename Data>
  explicit AbsentTerm(const Data&) {}
  void scalar(PairLane&) const {}
  void rates(PairLane&) const {}
};

}  // namespace sph::pair_loop
