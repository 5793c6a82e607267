#pragma once
#include "state/fix.h"

namespace sph {

// fix sph/shift A [max F] [correct yes|no]: Fickian particle shifting (Lind et al. 2012,
// J. Comput. Phys. 231:1499, eqs. (12)-(14); Skillen et al. 2013, CMAME 265:163, eq. (26))
// at the end of every step, for flows without a free surface:
//   δr_a = −D ∇C_a,  ∇C_a = Σ_b V_b ∇_a W_ab,  V_b = m_b/ρ_b,  D = A h U dt,
// with U the largest speed in the group (Xu, Stansby & Laurence 2009, J. Comput. Phys.
// 228:6703, take their α = U_max dt from it too, so particles at stagnation points, where the
// flow strains the lattice most, are shifted as well), capped at |δr_a| ≤ F dx_a,
// dx_a = V_a^(1/dim). Particles whose kernel sum C_a = Σ_b V_b W_ab (self included) is below
// 0.9 (a free surface or a void beside them) are not shifted. With `correct yes` the
// particle's velocity and density are carried to the new position to first order,
//   v_a += (δr_a·∇) v_a,  ρ_a += δr_a·∇ρ_a,  ∇f_a = Σ_b V_b (f_b − f_a) ∇_a W_ab
// (Xu et al. 2009 §3.3), so the shift does not diffuse the fields. All shifts are computed
// from the same state before any is applied.
class FixSphShift : public Fix {
 public:
  FixSphShift(std::string id, std::string group, std::uint32_t bit, double A, double maxFraction,
              bool correct)
      : Fix(std::move(id), std::move(group), bit), A_(A), max_(maxFraction), correct_(correct) {}
  std::string style() const override { return "sph/shift"; }
  std::string describe() const override;
  void contribute(PhysicsConfig& config) const override;
  void endOfStep(RunContext& context) override;

  static constexpr double kSurfaceKernelSum = 0.9;

 private:
  double A_, max_;
  bool correct_;
};

}  // namespace sph
