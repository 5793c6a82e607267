#pragma once
#include <array>

#include "core/communicator.h"
#include "domain/box.h"
#include "parallel/balance_params.h"
#include "parallel/decomposition.h"
#include "particles/particles.h"

namespace sph {

// The largest number of owned particles on a rank over the mean (1 for an even spread, and
// with no particles).
double imbalance(const Particles& particles, const Communicator& comm);

struct BalanceOutcome {
  double before = 1.0, after = 1.0;  // imbalance (`after` once the particles have moved)
  bool moved = false;                // the cuts changed (the particles then migrated)
};

// Moves the cuts along the chosen directions, one direction after the other, each cut by
// bisection on the global particle count below it, keeping every subdomain at least
// `minWidth` wide (the neighbour cutoff), then hands the particles to their new owners
// (collective). Nothing changes at or below the threshold, or on one rank.
BalanceOutcome balanceShift(Particles& particles, Decomposition& decomposition, const Box& box,
                            int dimension, const BalanceParams& params, double minWidth,
                            const Communicator& comm);

}  // namespace sph
