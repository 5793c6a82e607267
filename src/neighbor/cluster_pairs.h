#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbor/cell_grid.h"
#include "particles/particles.h"

namespace sph {

// Neighbour candidates as pairs of small clusters, after the cluster-pair scheme of GROMACS
// (Páll & Hess 2013, Comput. Phys. Commun. 184:2641). The sorted order of NeighborRanges is cut
// into clusters of up to kClusterSize consecutive positions within one column (stripe), which
// are spatially compact because a column is about a cluster's width across and sorted by x. Every
// pair of clusters whose bounding boxes lie within the cutoff is a tile: the pair loop computes a
// whole i-cluster × j-cluster tile with the j-cluster's particles in the lanes of one vector, so
// the lanes stay full whatever the lengths of the candidate runs, and masks the pairs beyond 2h.
//
// Threads and Newton's third law: the columns are grouped into chunks fixed by the scene (never
// by the thread count). Within a chunk each pair of particles is met once, from the earlier
// cluster, and its reaction is added to the later one. A pair whose clusters lie in different
// chunks is listed from both sides: the passes that sum a quantity of their own (density,
// gradient correction, wall states) take each side's own share; the pair loop meets it once,
// from the earlier chunk, with Newton's third law, and adds the later cluster's reactions to an
// export slot of the earlier chunk, which the later chunk adds to its sums once every chunk is
// done (one barrier). So one thread can own a chunk outright, and every sum is taken in an
// order that does not depend on the thread count.
class ClusterPairs {
 public:
  static constexpr int kClusterSize = 8;

  // `order` sorts the particles (owned and ghosts) by the cells of `grid`, whose columns are
  // the runs of cells along x (of any width across in y and z). With `interacts` (pair_coeff's
  // pairs of types, interacts[I * (ntypes + 1) + J]; null: all interact) a cluster also ends
  // where the type changes along its column, so that each holds one type, and the tiles of
  // types that do not interact are left out: the loop then needs no test of its own.
  void build(const Particles& particles, const CellGrid& grid, int dimension, double cutoff,
             const std::vector<bool>* interacts = nullptr, int ntypes = 0);

  size_t clusters() const { return clusterStart_.size() - 1; }
  // Cluster c holds sorted positions clusterStart(c) .. clusterStart(c + 1) - 1.
  std::uint32_t clusterStart(size_t c) const { return clusterStart_[c]; }

  struct Chunk {
    std::uint32_t firstCluster, endCluster;
    std::vector<std::uint32_t> tiles;  // j-clusters, per i-cluster (see below)
    // Per tile, bit i: the i-cluster's particle i lies within the cutoff of the j-cluster's
    // bounding box. The others have no pair in the tile (until the next build, as the cutoff
    // holds the skin) and skip it.
    std::vector<std::uint8_t> reach;
    // Per tile of another chunk (in [newtonEnd, tileEnd) of its cluster), how the pair loop
    // takes it: an export slot, counted from firstSlot, perhaps with kFirstOfSlot (the
    // j-cluster's chunk is later), kFromOtherSide (it is earlier: the pair loop meets the tile
    // from there) or kOwnShare (the j-cluster holds ghosts only, which keep no sums). Entries
    // of the chunk's own tiles are kOwnShare and unused.
    std::vector<std::uint32_t> exportSlot;
    std::uint32_t firstSlot = 0;         // the chunk's first export slot
    std::vector<std::uint32_t> imports;  // earlier chunks' slots for this chunk, ascending
    // The reaching i particles over the tiles the pair loop computes: the chunk's work.
    std::uint64_t rows = 0;
  };
  static constexpr std::uint32_t kOwnShare = 0xffffffffu, kFromOtherSide = 0xfffffffeu;
  // Set on a slot in the first of its tiles in the chunk's order, which sets the slot rather
  // than adds to it (so that no pass clears the slots).
  static constexpr std::uint32_t kFirstOfSlot = 0x80000000u;
  // All chunks' export slots, and the j-cluster of each.
  size_t exportSlots() const { return slotCluster_.size(); }
  std::uint32_t slotCluster(size_t slot) const { return slotCluster_[slot]; }
  const std::vector<Chunk>& chunks() const { return chunks_; }

  // The chunks that thread `thread` of `threads` takes: a contiguous run, of about the same
  // work (rows) as the other threads' runs. A static share rather than dynamic scheduling: a
  // thread then sums the same particles at every step, about those that the passes over
  // particles give it (threadShare), so that what it writes stays in its own core's cache
  // instead of being fetched from the other core's. Which thread sums a chunk changes no result.
  struct ChunkRange {
    std::int64_t begin, end;
  };
  ChunkRange threadChunks(int thread, int threads) const;
  // The tiles of i-cluster c within its chunk's `tiles`: [tileBegin, newtonEnd) are j-clusters
  // of the same chunk at or after c (Newton's third law; the pairs b > a of the tile), and
  // [newtonEnd, tileEnd) are j-clusters of other chunks (only c's own share).
  std::uint32_t tileBegin(size_t c) const { return tileBegin_[c]; }
  std::uint32_t newtonEnd(size_t c) const { return newtonEnd_[c]; }
  std::uint32_t tileEnd(size_t c) const { return tileEnd_[c]; }

  // The window of kClusterSize entries through which j-cluster j is read from arrays of
  // `entries` entries (at least kClusterSize): it starts at entry `first`, and the cluster's
  // own lanes are lo .. hi - 1. A cluster at the very end is read through a window shifted
  // back so that it ends there.
  struct Window {
    std::int64_t first;
    int lo, hi;
  };
  Window window(std::uint32_t j, std::int64_t entries) const {
    const std::int64_t start = clusterStart_[j];
    const std::int64_t first = std::min<std::int64_t>(start, entries - kClusterSize);
    const int lo = static_cast<int>(start - first);
    return {first, lo, lo + static_cast<int>(clusterStart_[j + 1] - start)};
  }

  // The bytes it holds (`info memory`).
  size_t memoryBytes() const;

  // The pairs the pair loop's tiles compute (reaching i particles × kClusterSize lanes, masked
  // ones included).
  std::uint64_t tilePairs() const { return tilePairs_; }

 private:
  std::vector<std::uint32_t> clusterStart_;
  std::vector<std::uint32_t> tileBegin_, newtonEnd_, tileEnd_;
  std::vector<Chunk> chunks_;
  std::vector<std::uint32_t> slotCluster_;
  std::vector<std::uint64_t> rowsBefore_;  // the rows of chunks 0 .. k - 1, for k = 0 .. chunks
  std::uint64_t tilePairs_ = 0;
};

}  // namespace sph
