#pragma once
#include <cstdint>
#include <vector>

#include "core/communicator.h"
#include "domain/box.h"
#include "parallel/decomposition.h"
#include "particles/particles.h"

namespace sph {

// Adds a particle of `type` and `mass` at each of `points`, numbered on from the largest id
// on any rank. Every rank passes the same points in the same order and keeps those of its own
// subdomain, so the ids do not depend on the number of ranks (collective).
void addNewParticles(Particles& particles, const std::vector<Vec3>& points, int type, double mass,
                     const Decomposition& decomposition, const Box& box, const Communicator& comm);

}  // namespace sph
