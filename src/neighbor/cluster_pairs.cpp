#include "neighbor/cluster_pairs.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "core/capacity_bytes.h"
namespace sph {

namespace {
// Chunks hold whole columns and about 1/kChunks of the particles each, but at least
// kMinChunk: enough chunks to share among threads, few enough that the pairs met from both
// sides (those across chunk borders) stay a small part of the work.
constexpr size_t kChunks = 32;
constexpr size_t kMinChunk = 1024;

struct Bounds {
  std::array<double, 3> lo, hi;
};

// The gap along one direction between the intervals [aLo, aHi] and [bLo, bHi] (0 where they
// overlap): what each of the distances below sums the squares of.
double gap(double aLo, double aHi, double bLo, double bHi) {
  return std::max({0.0, bLo - aHi, aLo - bHi});
}
// The squared distance between two boxes (0 where they overlap).
double gap2(const Bounds& a, const Bounds& b, int dimension) {
  double sum = 0.0;
  for (int d = 0; d < dimension; ++d) {
    const double g = gap(a.lo[d], a.hi[d], b.lo[d], b.hi[d]);
    sum += g * g;
  }
  return sum;
}
// The squared distance in direction d between a box and the cell column c of the grid.
double columnGap2(const CellGrid& grid, const Bounds& box, int c, int d) {
  const double lo = grid.cellLo(c, d);
  const double g = gap(box.lo[d], box.hi[d], lo, lo + grid.cellWidth(d));
  return g * g;
}
}  // namespace

void ClusterPairs::build(const Particles& P, const CellGrid& grid, int dimension, double cutoff,
                         const std::vector<bool>* interacts, int ntypes) {
  const auto& dims = grid.dims();
  const auto& start = grid.start();
  const std::vector<std::uint32_t>& order = grid.order();
  const size_t columns = static_cast<size_t>(dims[1]) * dims[2];
  const auto columnBegin = [&](size_t column) { return start[column * dims[0]]; };

  // Clusters: each column cut into runs of kClusterSize positions, the last one shorter, and
  // with a type filter also where the type changes.
  const auto typeAt = [&](std::uint32_t s) { return P.type[order[s]]; };
  std::vector<std::uint32_t> firstCluster(columns + 1);
  clusterStart_.clear();
  for (size_t column = 0; column < columns; ++column) {
    firstCluster[column] = static_cast<std::uint32_t>(clusterStart_.size());
    const std::uint32_t end = columnBegin(column + 1);
    for (std::uint32_t s = columnBegin(column); s < end;) {
      clusterStart_.push_back(s);
      std::uint32_t next = std::min<std::uint32_t>(s + kClusterSize, end);
      if (interacts) {
        for (std::uint32_t k = s + 1; k < next; ++k) {
          if (typeAt(k) != typeAt(s)) {
            next = k;
            break;
          }
        }
      }
      s = next;
    }
  }
  firstCluster[columns] = static_cast<std::uint32_t>(clusterStart_.size());
  const size_t count = clusterStart_.size();
  clusterStart_.push_back(static_cast<std::uint32_t>(order.size()));
  std::vector<std::uint32_t> columnOf(count);
  for (size_t column = 0; column < columns; ++column) {
    std::fill(columnOf.begin() + firstCluster[column], columnOf.begin() + firstCluster[column + 1],
              static_cast<std::uint32_t>(column));
  }

  std::vector<Bounds> bounds(count);
  // Whether a cluster holds an owned particle (a cluster of ghosts only never keeps its sums).
  std::vector<std::uint8_t> hasOwned(count, 0);
  const std::int64_t clusters = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t c = 0; c < clusters; ++c) {
    Bounds& b = bounds[static_cast<size_t>(c)];
    b.lo.fill(0.0), b.hi.fill(0.0);
    for (std::uint32_t s = clusterStart_[c]; s < clusterStart_[c + 1]; ++s) {
      const Vec3& x = P.x[order[s]];
      for (int d = 0; d < dimension; ++d) {
        b.lo[d] = s == clusterStart_[c] ? x[d] : std::min(b.lo[d], x[d]);
        b.hi[d] = s == clusterStart_[c] ? x[d] : std::max(b.hi[d], x[d]);
      }
      if (order[s] < P.owned()) hasOwned[static_cast<size_t>(c)] = 1;
    }
  }

  // Chunks of whole columns.
  chunks_.clear();
  const size_t target = std::max(kMinChunk, order.size() / kChunks);
  std::uint32_t chunkFirst = 0;
  for (size_t column = 0; column < columns; ++column) {
    const size_t held = columnBegin(column + 1) - clusterStart_[chunkFirst];
    if (held >= target || column + 1 == columns) {
      Chunk chunk;
      chunk.firstCluster = chunkFirst, chunk.endCluster = firstCluster[column + 1];
      if (chunk.endCluster > chunk.firstCluster) chunks_.push_back(std::move(chunk));
      chunkFirst = firstCluster[column + 1];
    }
  }
  std::vector<std::uint32_t> chunkOf(count);
  for (size_t k = 0; k < chunks_.size(); ++k) {
    std::fill(chunkOf.begin() + chunks_[k].firstCluster, chunkOf.begin() + chunks_[k].endCluster,
              static_cast<std::uint32_t>(k));
  }

  tileBegin_.assign(count, 0), newtonEnd_.assign(count, 0), tileEnd_.assign(count, 0);
  const double cut2 = cutoff * cutoff;
  // The columns within the cutoff on either side (more than one where columns are narrower
  // than the cutoff, as in 3D).
  const auto columnsWithin = [&](int d) {
    return static_cast<int>(std::ceil(cutoff / grid.cellWidth(d) - 1e-9));
  };
  const int yReach = columnsWithin(1), zReach = dimension == 3 ? columnsWithin(2) : 0;
  const std::int64_t chunkCount = static_cast<std::int64_t>(chunks_.size());
  // Per chunk, the j-cluster of each of its export slots, in cluster order.
  std::vector<std::vector<std::uint32_t>> slotClusters(chunks_.size());
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs)
  for (std::int64_t k = 0; k < chunkCount; ++k) {
    Chunk& chunk = chunks_[static_cast<size_t>(k)];
    std::vector<std::uint32_t> others, othersExport;
    std::vector<std::uint8_t> othersReach;
    chunk.tiles.clear(), chunk.reach.clear(), chunk.exportSlot.clear(), chunk.rows = 0;
    // Until the slots are numbered: the j-cluster of each export tile.
    std::vector<std::uint32_t>& exported = slotClusters[static_cast<size_t>(k)];
    exported.clear();
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      const Bounds& box = bounds[c];
      const auto [y, z] = grid.columnCell(columnOf[c]);
      const int b0 = grid.cellOf(box.lo[0] - cutoff, 0), b1 = grid.cellOf(box.hi[0] + cutoff, 0);
      const std::uint32_t iLength = clusterStart_[c + 1] - clusterStart_[c];
      // The i-cluster's positions, gathered once for all its candidate j-clusters.
      double points[3][kClusterSize] = {};
      for (std::uint32_t i = 0; i < iLength; ++i) {
        const Vec3& x = P.x[order[clusterStart_[c] + i]];
        for (int d = 0; d < dimension; ++d) points[d][i] = x[d];
      }
      tileBegin_[c] = static_cast<std::uint32_t>(chunk.tiles.size());
      others.clear(), othersReach.clear(), othersExport.clear();
      for (int dz = -zReach; dz <= zReach; ++dz) {
        for (int dy = -yReach; dy <= yReach; ++dy) {
          const int cy = y + dy, cz = z + dz;
          if (cy < 0 || cy >= dims[1] || cz < 0 || cz >= dims[2]) continue;
          if (columnGap2(grid, box, cy, 1) +
                  (dimension == 3 ? columnGap2(grid, box, cz, 2) : 0.0) >=
              cut2) {
            continue;
          }
          const size_t column = grid.column(cy, cz);
          const std::uint32_t first = start[grid.index(b0, cy, cz)];
          const std::uint32_t last = start[grid.index(b1, cy, cz) + 1];
          if (first == last) continue;
          // The clusters that hold positions first and last - 1: by arithmetic where every
          // cluster but a column's last is full, by search where types cut them.
          const auto clusterHolding = [&](std::uint32_t position) {
            if (!interacts) {
              return firstCluster[column] + (position - columnBegin(column)) / kClusterSize;
            }
            const auto from = clusterStart_.begin() + firstCluster[column];
            const auto to = clusterStart_.begin() + firstCluster[column + 1];
            return static_cast<std::uint32_t>(std::upper_bound(from, to, position) -
                                              clusterStart_.begin() - 1);
          };
          const std::uint32_t j0 = clusterHolding(first), j1 = clusterHolding(last - 1);
          for (std::uint32_t j = j0; j <= j1; ++j) {
            if (gap2(box, bounds[j], dimension) >= cut2) continue;
            if (interacts &&
                !(*interacts)[static_cast<size_t>(typeAt(clusterStart_[c]) * (ntypes + 1) +
                                                  typeAt(clusterStart_[j]))]) {
              continue;
            }
            const bool sameChunk = chunkOf[j] == static_cast<std::uint32_t>(k);
            // A cluster of ghosts only keeps no sums: it is met only for its owned partners'
            // shares, which Newton's third law gives them.
            if (!hasOwned[c] && (!sameChunk || !hasOwned[j])) continue;
            if (sameChunk && (j < c || (j == c && iLength < 2))) continue;
            // Which of the i particles come within the cutoff of j's box (gap2 of a point).
            const Bounds& other = bounds[j];
            unsigned reach = 0;
            for (std::uint32_t i = 0; i < iLength; ++i) {
              double sum = 0.0;
              for (int d = 0; d < dimension; ++d) {
                const double g = gap(points[d][i], points[d][i], other.lo[d], other.hi[d]);
                sum += g * g;
              }
              reach |= static_cast<unsigned>(sum < cut2) << i;
            }
            if (reach == 0) continue;
            (sameChunk ? chunk.tiles : others).push_back(j);
            (sameChunk ? chunk.reach : othersReach).push_back(static_cast<std::uint8_t>(reach));
            // A pair of two chunks: from the earlier one, unless the j-cluster keeps no sums. A
            // pair within the cutoff that this side reaches, the other side reaches too.
            std::uint32_t how = kOwnShare;
            if (!sameChunk && hasOwned[j]) {
              how = chunkOf[j] > static_cast<std::uint32_t>(k) ? j : kFromOtherSide;
            }
            if (!sameChunk) othersExport.push_back(how);
            if (how == kFromOtherSide) continue;
            chunk.rows += static_cast<std::uint64_t>(std::popcount(reach));
            pairs += static_cast<std::uint64_t>(std::popcount(reach)) * kClusterSize;
          }
        }
      }
      newtonEnd_[c] = static_cast<std::uint32_t>(chunk.tiles.size());
      chunk.exportSlot.resize(chunk.tiles.size(), kOwnShare);
      chunk.tiles.insert(chunk.tiles.end(), others.begin(), others.end());
      chunk.reach.insert(chunk.reach.end(), othersReach.begin(), othersReach.end());
      chunk.exportSlot.insert(chunk.exportSlot.end(), othersExport.begin(), othersExport.end());
      for (std::uint32_t how : othersExport) {
        if (how != kOwnShare && how != kFromOtherSide) exported.push_back(how);
      }
      tileEnd_[c] = static_cast<std::uint32_t>(chunk.tiles.size());
    }
    // One slot per j-cluster the chunk exports to, in cluster order, numbered within the chunk
    // (Chunk::firstSlot adds the chunks before it), the first of its tiles marked.
    std::sort(exported.begin(), exported.end());
    exported.erase(std::unique(exported.begin(), exported.end()), exported.end());
    std::vector<bool> written(exported.size(), false);
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      for (std::uint32_t t = newtonEnd_[c]; t < tileEnd_[c]; ++t) {
        std::uint32_t& how = chunk.exportSlot[t];
        if (how == kOwnShare || how == kFromOtherSide) continue;
        const auto local = static_cast<std::uint32_t>(
            std::lower_bound(exported.begin(), exported.end(), how) - exported.begin());
        how = local;
        if (!written[local]) {
          written[local] = true;
          how |= kFirstOfSlot;
        }
      }
    }
  }
  // The slots numbered over all chunks, in chunk order, and each chunk's imports: the slots
  // whose j-cluster it holds, in ascending order.
  slotCluster_.clear();
  for (size_t k = 0; k < chunks_.size(); ++k) {
    chunks_[k].firstSlot = static_cast<std::uint32_t>(slotCluster_.size());
    slotCluster_.insert(slotCluster_.end(), slotClusters[k].begin(), slotClusters[k].end());
    chunks_[k].imports.clear();
  }
  for (size_t slot = 0; slot < slotCluster_.size(); ++slot) {
    chunks_[chunkOf[slotCluster_[slot]]].imports.push_back(static_cast<std::uint32_t>(slot));
  }
  tilePairs_ = pairs;
  rowsBefore_.assign(chunks_.size() + 1, 0);
  for (size_t k = 0; k < chunks_.size(); ++k) rowsBefore_[k + 1] = rowsBefore_[k] + chunks_[k].rows;
}

size_t ClusterPairs::memoryBytes() const {
  size_t bytes = capacityBytes(clusterStart_) + capacityBytes(tileBegin_) +
                 capacityBytes(newtonEnd_) + capacityBytes(tileEnd_) + capacityBytes(slotCluster_) +
                 capacityBytes(rowsBefore_) + chunks_.capacity() * sizeof(Chunk);
  for (const Chunk& chunk : chunks_) {
    bytes += capacityBytes(chunk.tiles) + capacityBytes(chunk.reach) +
             capacityBytes(chunk.exportSlot) + capacityBytes(chunk.imports);
  }
  return bytes;
}

ClusterPairs::ChunkRange ClusterPairs::threadChunks(int thread, int threads) const {
  const std::int64_t chunks = static_cast<std::int64_t>(chunks_.size());
  if (chunks == 0) return {0, 0};
  // Thread t starts at the first chunk with at least t / threads of the work before it; the
  // last thread ends at the last chunk, so that chunks without rows are summed too (their
  // sums are set to zero there).
  const auto start = [&](int t) -> std::int64_t {
    if (t <= 0) return 0;
    if (t >= threads) return chunks;
    const std::uint64_t total = rowsBefore_.back();
    const std::uint64_t target =
        (total * static_cast<std::uint64_t>(t) + threads - 1) / static_cast<std::uint64_t>(threads);
    return std::lower_bound(rowsBefore_.begin(), rowsBefore_.end() - 1, target) -
           rowsBefore_.begin();
  };
  return {start(thread), start(thread + 1)};
}

}  // namespace sph
