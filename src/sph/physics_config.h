#pragma once
#include <optional>

namespace sph {

// What the fixes of a scene switch on in the pair loop, gathered once at the start of a run.
struct PhysicsConfig {
  bool continuity = false;               // fix sph/density/continuity: dρ/dt
  bool energy = false;                   // fix sph/pressure idealgas: de/dt with AV heating
  std::optional<double> diffusionDelta;  // fix sph/density/diffusion δ
  bool neighborList = false;             // a fix reads the index list (RunContext::neighbors)
};

}  // namespace sph
