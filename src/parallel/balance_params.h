#pragma once
#include <array>

namespace sph {

// LAMMPS's `balance THRESH shift DIMS NITER STOPTHRESH` (and fix balance): where the
// particles are unevenly spread over the ranks (a dam break's fluid fills a corner of its
// box), the cuts of the processor grid move along DIMS so that each slab of subdomains holds
// an equal share of them.
struct BalanceParams {
  double threshold = 1.0;  // rebalance only above this imbalance (max / mean particles)
  std::array<bool, 3> dims{false, false, false};
  int iterations = 20;         // bisection steps per cut
  double stopThreshold = 1.0;  // a cut stops early once its slabs are within this of even
};

// fix balance: the same every `every` steps, at the next neighbour-list rebuild.
struct BalanceSchedule {
  int every = 1;
  BalanceParams params;
};

}  // namespace sph
