#pragma once
#include "core/communicator.h"
#include "particles/particles.h"

namespace sph {

// Whether every owned particle on every rank has one and the same mass (no particles: true, as
// no two differ; `info` then names the loop a lattice of one fluid takes), so that a run may take
// the pair loop's one-mass form (PhysicsConfig::oneMass). Masses change only between runs (mass,
// set, read_data), and ghosts copy them, so a run asks once.
bool oneMassEverywhere(const Particles& particles, const Communicator& comm);

}  // namespace sph
