#pragma once
#include "domain/box.h"
#include "particles/particles.h"

namespace sph {

// Wraps owned particles back into the box across periodic faces.
void wrapPeriodic(Particles& particles, const Box& box, int dimension);

// Replaces the ghosts with the periodic images of owned particles that lie within `cutoff` of
// a periodic face, including edge and corner images (each direction is done in turn over
// owned particles and the ghosts made so far). A cutoff beyond half the box gives a particle
// images on both sides, and several beyond the whole box.
void createPeriodicGhosts(Particles& particles, const Box& box, int dimension, double cutoff);

}  // namespace sph
