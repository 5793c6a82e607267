#pragma once
#include "state/fix.h"

namespace sph {

// fix nve/sph and nve/sph/stationary: kick-drift-kick (velocity Verlet) with density and
// energy advanced the same way, so forces at step n+1 see ρ and e predicted to n+1 rather
// than lagging half a step:
//   v½ = v + ½Δt a,  x += Δt v½,  v* = v + Δt a            (initialIntegrate)
//   ρ½ = ρ + ½Δt dρ, ρ* = ρ + Δt dρ   (and e likewise)
//   forces at (x, v*, ρ*, e*)
//   v = v½ + ½Δt a,  ρ = ρ½ + ½Δt dρ,  e = e½ + ½Δt de      (finalIntegrate)
// Second order in Δt. `stationary` particles (walls) keep x and v; their ρ and e evolve.
//
// LAMMPS's fix sph and sph/stationary (FixSPH::initial_integrate) are the same scheme but for
// the ρ and e the forces see: ρ½ and e½, half a step behind (Scheme::Lammps).
class FixNveSph : public Fix {
 public:
  enum class Scheme { Predicted, Lammps };
  FixNveSph(std::string id, std::string group, std::uint32_t bit, bool stationary,
            Scheme scheme = Scheme::Predicted)
      : Fix(std::move(id), std::move(group), bit), stationary_(stationary), scheme_(scheme) {}
  std::string style() const override {
    if (scheme_ == Scheme::Lammps) return stationary_ ? "sph/stationary" : "sph";
    return stationary_ ? "nve/sph/stationary" : "nve/sph";
  }
  std::string describe() const override { return style(); }
  void initialIntegrate(RunContext& context) override;
  void finalIntegrate(RunContext& context) override;

 private:
  bool stationary_;
  Scheme scheme_;
};

}  // namespace sph
