#pragma once
#include <cstdint>
#include <vector>

#include "neighbor/cell_grid.h"
#include "neighbor/cluster_pairs.h"
#include "particles/particles.h"

namespace sph {

// The pair loop's neighbour structure. All particles (owned and ghosts) are sorted into
// columns along x (one cutoff high in 2D; in 3D about as high and deep as a cluster of
// particles is across: cellSize), and, within a column, into bins an eighth of a cutoff wide
// along x. Consecutive sorted positions are then close in space, so the sorted order cut into
// short pieces gives compact clusters, and the cluster pairs within the cutoff (ClusterPairs)
// hold every pair of particles within it (of the pairs of types that interact, with
// `interacts`: ClusterPairs::build).
class NeighborRanges {
 public:
  void build(const Particles& particles, int dimension, double cutoff,
             const std::vector<bool>* interacts = nullptr, int ntypes = 0);

  // Sorted position k holds particle order()[k].
  const std::vector<std::uint32_t>& order() const { return grid_.order(); }
  bool identityOrder() const { return identity_; }
  const ClusterPairs& clusters() const { return clusters_; }
  double cutoff() const { return cutoff_; }
  // Which build this is, unique over every NeighborRanges of the process (0: none yet), so
  // that structures derived from one build know when they are stale.
  std::uint64_t generation() const { return generation_; }
  // The bytes it holds (`info memory`).
  size_t memoryBytes() const { return grid_.memoryBytes() + clusters_.memoryBytes(); }

  // The cells the sort uses (also for ordering owned particles in memory the same way): in 3D
  // from the cutoff and the owned particles' mean volume m/rho, columns from one cutoff down
  // to a quarter of one across, so that clusters are compact in every direction; in 2D
  // columns one cutoff across.
  static Vec3 cellSize(const Particles& particles, int dimension, double cutoff);

 private:
  CellGrid grid_;
  ClusterPairs clusters_;
  bool identity_ = true;
  double cutoff_ = 0.0;
  std::uint64_t generation_ = 0;
};

}  // namespace sph
