#include "run/neighbor_manager.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "neighbor/cell_grid.h"
#include "neighbor/periodic_ghosts.h"
#include "parallel/balance.h"
#include "parallel/domain_exchange.h"
#include "run/run_state_digest.h"

namespace sph {

namespace {
// Shrink-wrapped directions: the box follows the particles (with a small margin so that the
// particle at the top is inside the half-open box).
void shrinkWrap(System& system) {
  Box& box = system.box;
  const Particles& P = system.particles;
  const Communicator& comm = world();
  const bool none = comm.sum(static_cast<std::int64_t>(P.owned())) == 0;
  for (int d = 0; d < system.dimension; ++d) {
    if (box.boundary[d] != BoundaryKind::Shrink || none) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t i = 0; i < P.owned(); ++i)
      lo = std::min(lo, P.x[i][d]), hi = std::max(hi, P.x[i][d]);
    lo = comm.min(lo), hi = comm.max(hi);
    const double margin = 1e-9 * std::max(1.0, hi - lo);
    box.lo[d] = lo - margin;
    box.hi[d] = hi + margin;
  }
}
// The halo reaches one subdomain over: each must be at least the cutoff wide where it has a
// neighbour (the same test on every rank, which all know the grid).
void checkSubdomains(const System& system, double cutoff) {
  const Decomposition& D = system.decomposition;
  for (int d = 0; d < system.dimension; ++d) {
    if (D.grid()[d] == 1) continue;
    const double width = D.narrowest(system.box, d);
    if (width < cutoff) {
      throw RunError(fmt::format(
          "run: at step {}: the {} subdomains along {} are as narrow as {:.6g} m, less than the "
          "cutoff 2h + skin = {:.6g} m; use fewer ranks along {} (processors)",
          system.step, D.grid()[d], "xyz"[d], width, cutoff, "xyz"[d]));
    }
  }
}
}  // namespace

bool NeighborManager::start(System& system) {
  NeighborBuildRecord& record = system.lastBuild;
  Particles& P = system.particles;
  // On several ranks every one must continue, or none.
  const bool continues =
      !world().any(!(record.stateDigest != 0 && record.cutoff == support_ + skin_ &&
                     record.stateDigest == runStateDigest(system)));
  neighborsReplayed_ = false;
  if (!continues) {
    rebuild(system);
    return false;
  }
  // A restart file read on another decomposition holds the forces but no build positions
  // (restart_file.cpp): the neighbours are built anew from where the particles are.
  if (world().any(record.positions.size() != P.owned())) {
    rebuild(system);
    return true;
  }
  neighborsReplayed_ = true;
  // Sort the positions of that build again: they were sorted then, so the order stays, and
  // the runs, the ghosts and the list come out as they were. Then the particles go back to
  // where they are now.
  P.clearGhosts();
  const std::int64_t step = record.step;
  const VectorField now = P.x;
  P.x = record.positions;
  const std::int64_t currentStep = system.step;
  system.step = step;
  replaying_ = true;
  rebuild(system);
  replaying_ = false;
  system.step = currentStep;
  for (size_t k = 0; k < lastPermutation_.size(); ++k) {
    if (lastPermutation_[k] != k) {
      throw std::logic_error("neighbour restart: the positions of the last build re-sorted");
    }
  }
  P.x.setPrefix(now);
  refreshGhosts(P);
  return true;
}

void NeighborManager::finish(System& system, bool valid) const {
  system.lastBuild.stateDigest = valid ? runStateDigest(system) : 0;
}

void NeighborManager::rebuild(System& system) {
  Particles& P = system.particles;
  const double cutoff = support_ + skin_;
  const Communicator& comm = world();
  P.clearGhosts();
  wrapPeriodic(P, system.box, system.dimension);
  shrinkWrap(system);
  if (comm.parallel()) {
    // fix balance moves the cuts (and the particles) where due; not while the last run's
    // structures are rebuilt, which must come out as they were.
    if (balance_ && !replaying_ && system.step >= nextBalance_) {
      balanceShift(system.particles, system.decomposition, system.box, system.dimension,
                   balance_->params, cutoff, comm);
      nextBalance_ = system.step + balance_->every;
    }
    checkSubdomains(system, cutoff);
    migrateParticles(P, system.decomposition, system.box, comm);
  }
  // Reorder owned particles as the runs sort them, so that neighbours are close in memory
  // and, without ghosts, the pair loop's arrays are in particle order.
  CellGrid grid;
  grid.build(P.x, P.owned(), system.dimension,
             NeighborRanges::cellSize(P, system.dimension, cutoff));
  lastPermutation_ = grid.order();
  P.permuteOwned(lastPermutation_);
  if (comm.parallel()) {
    createHaloGhosts(P, system.decomposition, system.box, system.dimension, cutoff, comm);
  } else {
    createPeriodicGhosts(P, system.box, system.dimension, cutoff);
  }
  ranges_.build(P, system.dimension, cutoff,
                system.allPairsInteract() ? nullptr : &system.interacts, system.ntypes);
  if (needList_) list_.build(P, system.dimension, cutoff, system.interacts, system.ntypes);
  NeighborBuildRecord& record = system.lastBuild;
  record.positions = P.x.prefix(P.owned());
  record.step = system.step;
  record.cutoff = cutoff;
  record.stateDigest = 0;
  ++builds_;
}

double NeighborManager::candidatePairs() const {
  return static_cast<double>(ranges_.clusters().tilePairs());
}

bool NeighborManager::due(const System& system, double largestMove2) const {
  const NeighborSettings& s = system.neighbor;
  const std::int64_t since = system.step - system.lastBuild.step;
  if (since < s.delay || since % std::max(1, s.every) != 0) return false;
  if (!s.check) return true;
  return world().max(largestMove2) > 0.25 * skin_ * skin_;
}

bool NeighborManager::update(System& system, bool force, double largestMove2,
                             const std::function<void()>& beforeRebuild) {
  if (force || due(system, largestMove2)) {
    if (beforeRebuild) beforeRebuild();
    rebuild(system);
    return true;
  }
  // Only the fixes that read neighbours (updateDensity) look at the ghosts before the run
  // refreshes them after the equation of state; without them, this refresh (one exchange
  // round on several ranks) would be overwritten unread.
  if (ghostsForFixes_) refreshGhosts(system.particles);
  return false;
}

}  // namespace sph
