#pragma once
#include <cstdint>
#include <optional>

#include "parallel/balance_params.h"
#include "particles/vector_field.h"

namespace sph {

// What the fixes of a scene switch on in the pair loop, gathered once at the start of a run.
struct PhysicsConfig {
  bool continuity = false;    // fix sph/density/continuity: dρ/dt
  bool energy = false;        // fix sph/pressure idealgas: de/dt with AV heating
  bool evolveEnergy = false;  // some pair term gives de/dt (set by the run)
  // Every particle, on every rank, has the same mass (set by the run): the compiled pair loops
  // then take their one-mass form, which leaves the masses out of the pair sums.
  bool oneMass = false;
  std::optional<double> diffusionDelta;    // fix sph/density/diffusion δ
  bool diffusionHydrostatic = false;       // ... hydrostatic yes: Fourtakas et al. (2019)
  Vec3 gravity = Vec3::Zero();             // the sum of the fixes gravity' accelerations
  int gravityFixes = 0;                    // how many fixes gravity there are
  std::uint32_t extrapolatedWalls = 0;     // the groups of fixes sph/wall/adami (bits)
  bool neighborList = false;               // a fix reads the index list (RunContext::neighbors)
  bool neighborsBeforeForces = false;      // a fix reads neighbours in updateDensity
  std::optional<BalanceSchedule> balance;  // fix balance (several MPI ranks)
};

}  // namespace sph
