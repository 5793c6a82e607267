#pragma once
#include <cstdint>
#include <vector>

#include "neighbor/cell_grid.h"
#include "particles/particles.h"

namespace sph {

// Neighbour candidates as a few contiguous runs of a sorted particle order instead of a list
// of indices. All particles (owned and ghosts) are sorted into stripes one cutoff high (in 3D,
// columns one cutoff high and deep) and, within a stripe, into bins an eighth of a cutoff wide
// along x. Every particle within the cutoff of an owned particle a then lies in one run per
// neighbouring stripe (3 in 2D, 9 in 3D): the bins that overlap [x_a − w, x_a + w], with
// w = sqrt(cutoff² − δ²) and δ the distance from a to the stripe. The pair loop reads the runs
// with unit-stride loads, no gathers, and masks the pairs beyond 2h; a particle costs 24 bytes
// of runs in 2D against about 100 for a full list.
class NeighborRanges {
 public:
  struct Run {
    std::uint32_t start, length;  // sorted positions start .. start + length - 1
  };

  void build(const Particles& particles, int dimension, double cutoff);

  // Sorted position k holds particle order()[k]; sortedIndex(i) is the inverse.
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::uint32_t sortedIndex(size_t i) const { return sortedIndex_[i]; }
  bool identityOrder() const { return identity_; }
  // The runs of owned particle i.
  const Run* runs(size_t i) const { return runs_.data() + i * runsPerParticle_; }
  int runsPerParticle() const { return runsPerParticle_; }
  std::uint64_t candidates() const { return candidates_; }  // all runs' lengths together
  double cutoff() const { return cutoff_; }

  // The cells the sort uses (also for ordering owned particles in memory the same way).
  static Vec3 cellSize(int dimension, double cutoff);

 private:
  CellGrid grid_;
  std::vector<std::uint32_t> order_, sortedIndex_;
  std::vector<Run> runs_;
  int runsPerParticle_ = 3;
  bool identity_ = true;
  std::uint64_t candidates_ = 0;
  double cutoff_ = 0.0;
};

}  // namespace sph
