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

// At the end of a step: a non-finite velocity, density or energy is a RunError naming the
// step, the particle and the quantity. Positions change only in the integrators' first half
// (initialIntegrate, postIntegrate), which checkMovedParticles checks, so they are not read.
void checkFinite(const System& system, bool energy);

// What checkMovedParticles found: whether particles were removed (the neighbour list must be
// rebuilt), and the largest squared move of a particle since the last neighbour build
// (NeighborManager::update; infinite where the build recorded other particles).
struct MoveCheck {
  bool removed = false;
  double largestMove2 = 0.0;
};

// After a move, in one pass over the particles: non-finite positions, velocities, densities or
// energies are a RunError as for checkFinite, then particles that left a fixed boundary are a
// RunError naming the particle and the face, or are removed and counted under thermo_modify
// lost ignore (`beforeRemoval` is called just before); and each particle's move since the
// last build, so that the rebuild check needs no pass of its own.
MoveCheck checkMovedParticles(System& system, bool energy,
                              const std::function<void()>& beforeRemoval = {});

}  // namespace sph
