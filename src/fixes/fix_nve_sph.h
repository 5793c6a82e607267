#pragma once
#include "fixes/fix.h"

namespace sph {

// fix nve/sph and nve/sph/stationary: kick-drift-kick (velocity Verlet) with density and
// energy advanced the same way, so forces at step n+1 see ρ and e predicted to n+1 rather
// than lagging half a step:
//   v½ = v + ½Δt a,  x += Δt v½,  v* = v + Δt a            (initialIntegrate)
//   ρ½ = ρ + ½Δt dρ, ρ* = ρ + Δt dρ   (and e likewise)
//   forces at (x, v*, ρ*, e*)
//   v = v½ + ½Δt a,  ρ = ρ½ + ½Δt dρ,  e = e½ + ½Δt de      (finalIntegrate)
// Second order in Δt. `stationary` particles (walls) keep x and v; their ρ and e evolve.
class FixNveSph : public Fix {
 public:
  FixNveSph(std::string id, std::string group, std::uint32_t bit, bool stationary)
      : Fix(std::move(id), std::move(group), bit), stationary_(stationary) {}
  std::string style() const override { return stationary_ ? "nve/sph/stationary" : "nve/sph"; }
  std::string describe() const override { return style(); }
  void initialIntegrate(RunContext& context) override;
  void finalIntegrate(RunContext& context) override;

 private:
  bool stationary_;
};

}  // namespace sph
