#pragma once
#include <cstdint>
#include <vector>

#include "particles/particles.h"

namespace sph {

// What the last neighbour build saw, kept in the System between runs (and in restart files)
// so that the next run can rebuild the neighbour structures exactly as they were: sorting the
// positions of that build again gives the same particle order, runs and ghosts, so the pair
// sums keep their order and `run N` twice gives the bits of `run 2N`.
struct NeighborBuildRecord {
  VectorField positions;  // owned particles' positions at the build, in particle order
  std::int64_t step = 0;  // the step of the build
  double cutoff = 0.0;    // 2h + skin
  // particleStateDigest of the state the last run left; 0: no run left it (or it failed), so
  // the next run builds afresh.
  std::uint64_t stateDigest = 0;
};

}  // namespace sph
