#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "particles/particles.h"

namespace sph {

// The state a failed step returns to, kept cheaply: a step changes only the integrated
// fields (x, v, ρ, e) and the pressure of the owned particles in place, so those are copied
// before it (48 to 72 bytes a particle, by dimension and energy, rather than the whole store). A
// rebuild's reordering is applied to the copy as well; only a step that removes lost particles
// keeps a whole copy, taken just before the removal. Derived fields (forces, dρ/dt) are not
// restored: the next run computes them afresh.
class StepRollback {
 public:
  void save(const Particles& particles, bool energy);
  // The owned particles were reordered: new index k holds old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);
  // Particles are about to be removed: keep the whole store as it was before the step.
  void saveWhole(const Particles& particles);
  // Puts the saved state back.
  void restore(Particles& particles);
  // The bytes the copy holds (`info memory`).
  size_t memoryBytes() const;

 private:
  VectorField x_, v_;
  std::vector<double> rho_, e_, p_;
  std::vector<double> scratch_;
  bool energy_ = false;
  std::optional<Particles> whole_;
};

}  // namespace sph
