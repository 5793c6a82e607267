#pragma once
#include "core/log.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "sph/physics_config.h"
#include "state/system.h"

namespace sph {

// What fixes see while a run is going: the state, the current neighbour list (ghosts
// up to date) and what the scene switched on.
struct RunContext {
  System& system;
  Log& log;
  const NeighborList& neighbors;
  PhysicsConfig config;
  double deltaP = 0.0;  // tensCorr's Δp, resolved
  // The cluster pairs, where the pair loop runs over them (all pairs of types interact).
  const NeighborRanges* clusters = nullptr;

  const PairSphParams& pair() const { return *system.pair; }
  int dimension() const { return system.dimension; }
  double dt() const { return system.dt; }
};

}  // namespace sph
