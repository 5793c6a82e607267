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
  const std::vector<std::uint32_t>& order() const { return grid_.order(); }
  std::uint32_t sortedIndex(size_t i) const { return sortedIndex_[i]; }
  bool identityOrder() const { return identity_; }
  // The runs of owned particle i.
  const Run* runs(size_t i) const { return runs_.data() + i * runsPerParticle_; }
  int runsPerParticle() const { return runsPerParticle_; }
  std::uint64_t candidates() const { return candidates_; }  // all runs' lengths together
  double cutoff() const { return cutoff_; }

  // The stripes (2D) or columns (3D) of the sort, grouped for a pair loop that applies
  // Newton's third law: a centre particle then visits only candidates later in the sorted
  // order and adds each pair's reaction to them, which lie in its own column or in the later
  // columns among its neighbours ((y+1) in 2D; (y+1, z), (y-1..y+1, z+1) in 3D). Two columns of
  // one colour never write to the same column (colour y mod 2 in 2D; y mod 3 + 3 (z mod 2) in
  // 3D), so the columns of a colour can run in parallel, one colour after another. Column c
  // holds sorted positions columnStart(c) .. columnStart(c + 1) - 1.
  const std::vector<std::vector<std::uint32_t>>& columnsByColour() const { return byColour_; }
  std::uint32_t columnStart(size_t c) const { return columnStart_[c]; }

  // The cells the sort uses (also for ordering owned particles in memory the same way).
  static Vec3 cellSize(int dimension, double cutoff);

 private:
  CellGrid grid_;
  std::vector<std::uint32_t> sortedIndex_;
  std::vector<Run> runs_;
  std::vector<std::uint32_t> columnStart_;
  std::vector<std::vector<std::uint32_t>> byColour_;
  int runsPerParticle_ = 3;
  bool identity_ = true;
  std::uint64_t candidates_ = 0;
  double cutoff_ = 0.0;
};

}  // namespace sph
