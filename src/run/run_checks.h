#pragma once
#include <functional>

#include "sph/physics_config.h"
#include "state/system.h"

namespace sph {

// Everything a run needs, checked before the first step; throws InputError naming the run
// command and what is missing (no box, no particles, no pair style or pair_coeff, a particle
// without mass or density, tensCorr without a Δp, a cutoff larger than half a periodic box).
void checkReadyToRun(const System& system, const PhysicsConfig& config);

// The neighbour-list cutoff 2h + skin (skin default: 0.1 of the support 2h); needs a pair
// style.
double listCutoff(const System& system);

// tensCorr's Δp: the value given, else the lattice's nearest spacing.
double resolveDeltaP(const System& system);

// Non-finite positions, velocities or energies, or a density that is not a positive finite
// number, are a RunError naming the step, the particle and the quantity.
void checkFinite(const System& system, bool energy);

// After a move, in one pass over the particles: checkFinite, then particles that left a fixed
// boundary are a RunError naming the particle and the face, or are removed and counted under
// thermo_modify lost ignore; returns true when particles were removed (the neighbour list must
// be rebuilt); `beforeRemoval` is called just before.
bool checkMovedParticles(System& system, bool energy,
                         const std::function<void()>& beforeRemoval = {});

}  // namespace sph
