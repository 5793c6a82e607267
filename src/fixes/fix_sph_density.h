#pragma once
#include "sph/force_loop.h"
#include "state/fix.h"

namespace sph {

// fix sph/density/continuity: switches on dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab in the pair loop
// (Monaghan 1992); the integrator advances ρ with it.
class FixSphDensityContinuity : public Fix {
 public:
  using Fix::Fix;
  std::string style() const override { return "sph/density/continuity"; }
  std::string describe() const override { return style(); }
  void contribute(PhysicsConfig& config) const override;
};

// fix sph/density/summation [every N]: ρ_a = Σ_b m_b W_ab every N steps (N = 1 default).
// fix sph/density/corr shepard every N: the Shepard filter ρ_a = Σ m_b W / Σ (m_b/ρ_b) W.
// LammpsQuadric: the summation of LAMMPS's sph/rhosum, with its quadric kernel.
class FixSphDensityKernelSum : public Fix {
 public:
  enum class Kind { Summation, Shepard, LammpsQuadric };
  // `types` (TypePairs::types(), empty for all): the types summed, over partners of them only.
  FixSphDensityKernelSum(std::string id, std::string group, std::uint32_t bit, Kind kind, int every,
                         std::vector<std::uint8_t> types = {})
      : Fix(std::move(id), std::move(group), bit),
        kind_(kind),
        every_(every),
        types_(std::move(types)) {}
  std::string style() const override {
    return kind_ == Kind::Shepard ? "sph/density/corr" : "sph/density/summation";
  }
  std::string describe() const override;
  void contribute(PhysicsConfig& config) const override;
  void updateDensity(RunContext& context) override;

 private:
  Kind kind_;
  int every_;
  std::vector<std::uint8_t> types_;
  SummationArrays arrays_;  // kept from step to step
};

// fix sph/density/diffusion DELTA: δ-SPH density diffusion (Molteni & Colagrossi 2009,
// Antuono et al. 2010), 2 δ h c̄ Σ_b (ρ_a − ρ_b) F(r) m_b/ρ_b added to dρ/dt.
class FixSphDensityDiffusion : public Fix {
 public:
  // hydrostatic: less the density difference of a column at rest (Fourtakas et al. 2019).
  FixSphDensityDiffusion(std::string id, std::string group, std::uint32_t bit, double delta,
                         bool hydrostatic)
      : Fix(std::move(id), std::move(group), bit), delta_(delta), hydrostatic_(hydrostatic) {}
  std::string style() const override { return "sph/density/diffusion"; }
  std::string describe() const override;
  void contribute(PhysicsConfig& config) const override;

 private:
  double delta_;
  bool hydrostatic_;
};

}  // namespace sph
