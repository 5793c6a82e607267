#include "parallel/balance.h"

#include <algorithm>
#include <cmath>

#include "parallel/domain_exchange.h"

namespace sph {

double imbalance(const Particles& P, const Communicator& comm) {
  const auto n = static_cast<std::int64_t>(P.owned());
  const double total = static_cast<double>(comm.sum(n));
  if (total == 0.0) return 1.0;
  return static_cast<double>(comm.max(n)) / (total / comm.size());
}

namespace {
// What balancing reads and moves.
struct BalancedScene {
  Particles& particles;
  Decomposition& decomposition;
  const Box& box;
  int dimension;
};

// The global number of owned particles whose coordinate d lies below `fraction` of the box.
double countBelow(const BalancedScene& s, int d, double fraction, const Communicator& comm) {
  const Particles& P = s.particles;
  const double limit = s.box.lo[d] + fraction * s.box.length()[d];
  const std::vector<double>& x = P.x.component(d);
  std::int64_t below = 0;
  for (size_t i = 0; i < P.owned(); ++i) below += x[i] < limit;
  return static_cast<double>(comm.sum(below));
}

// Cuts along d that give each slab an equal share of the particles, then widened where a
// slab is narrower than `minWidth` (a fraction of the box here).
std::vector<double> shiftedCuts(const BalancedScene& s, int d, const BalanceParams& params,
                                double minWidth, const Communicator& comm) {
  const int slabs = s.decomposition.grid()[d];
  std::vector<double> cuts = s.decomposition.cuts(d);
  const double total =
      static_cast<double>(comm.sum(static_cast<std::int64_t>(s.particles.owned())));
  for (int k = 1; k < slabs; ++k) {
    const double target = total * k / slabs;
    double lo = cuts[static_cast<size_t>(k) - 1], hi = 1.0;
    double cut = std::clamp(cuts[static_cast<size_t>(k)], lo, hi);
    for (int it = 0; it < params.iterations; ++it) {
      const double below = countBelow(s, d, cut, comm);
      if (std::abs(below - target) <= (params.stopThreshold - 1.0) * total / slabs) break;
      (below < target ? lo : hi) = cut;
      cut = 0.5 * (lo + hi);
    }
    cuts[static_cast<size_t>(k)] = cut;
  }
  if (slabs * minWidth >= 1.0) return s.decomposition.cuts(d);  // cannot hold the cutoff
  for (int k = 1; k < slabs; ++k) {  // from the low end, then from the high end
    auto& c = cuts[static_cast<size_t>(k)];
    c = std::max(c, cuts[static_cast<size_t>(k) - 1] + minWidth);
  }
  for (int k = slabs - 1; k >= 1; --k) {
    auto& c = cuts[static_cast<size_t>(k)];
    c = std::min(c, cuts[static_cast<size_t>(k) + 1] - minWidth);
  }
  return cuts;
}
}  // namespace

BalanceOutcome balanceShift(Particles& particles, Decomposition& decomposition, const Box& box,
                            int dimension, const BalanceParams& params, double minWidth,
                            const Communicator& comm) {
  const BalancedScene s{particles, decomposition, box, dimension};
  BalanceOutcome outcome;
  outcome.before = outcome.after = imbalance(s.particles, comm);
  if (!comm.parallel() || outcome.before <= params.threshold) return outcome;
  for (int d = 0; d < s.dimension; ++d) {
    if (!params.dims[static_cast<size_t>(d)] || s.decomposition.grid()[d] == 1) continue;
    // (A floor on the width, so that no subdomain is empty of space before a pair style
    // gives the cutoff.)
    const double width = std::max(minWidth / s.box.length()[d], 1e-6);
    std::vector<double> cuts = shiftedCuts(s, d, params, width, comm);
    if (cuts == s.decomposition.cuts(d)) continue;
    s.decomposition.setCuts(d, std::move(cuts));
    outcome.moved = true;
  }
  if (!outcome.moved) return outcome;
  migrateParticles(s.particles, s.decomposition, s.box, comm);
  outcome.after = imbalance(s.particles, comm);
  return outcome;
}

}  // namespace sph
