#pragma once
#include "app/system.h"
#include "sph/physics_config.h"

namespace sph {

// Everything a run needs, checked before the first step; throws InputError naming the run
// command and what is missing (no box, no particles, no pair style or pair_coeff, a particle
// without mass or density, tensCorr without a Δp, a cutoff larger than half a periodic box).
void checkReadyToRun(const System& system, const PhysicsConfig& config, double cutoff);

// tensCorr's Δp: the value given, else the lattice's nearest spacing.
double resolveDeltaP(const System& system);

// After each step: non-finite positions, velocities, densities or energies are a RunError
// naming the step, the particle and the quantity. Particles that left a fixed boundary are
// an error too, or are removed and counted under thermo_modify lost ignore; returns true
// when particles were removed (the neighbour list must be rebuilt).
bool checkState(System& system, bool energy);

}  // namespace sph
