// How the cluster pairs are cut into chunks and shared among threads: the columns' order keeps
// a 3D chunk compact, and each thread takes a contiguous run of chunks of about equal work.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <numeric>
#include <set>

#include "neighbor/cell_grid.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/random_patch.h"

using namespace sph;
using sph::test::randomPatch;

namespace {
// The tiles within one chunk (Newton's third law: each pair once) over all tiles.
double newtonShare(const ClusterPairs& clusters) {
  double newton = 0.0, all = 0.0;
  for (const ClusterPairs::Chunk& chunk : clusters.chunks()) {
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      newton += clusters.newtonEnd(c) - clusters.tileBegin(c);
      all += clusters.tileEnd(c) - clusters.tileBegin(c);
    }
  }
  return newton / all;
}
}  // namespace

TEST_CASE("columns: by y in 2D, along a Hilbert curve in 3D, each numbered once", "[neighbor]") {
  const double dx = 0.001;
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    const Particles P = randomPatch(dimension, dimension == 2 ? 40 : 16, dx, 3);
    CellGrid grid;
    grid.build(P.x, P.size(), dimension, Vec3(0.5 * dx, dx, dx));
    const auto& dims = grid.dims();
    const std::uint32_t columns = static_cast<std::uint32_t>(dims[1] * dims[2]);
    std::set<std::uint32_t> numbers;
    for (int z = 0; z < dims[2]; ++z) {
      for (int y = 0; y < dims[1]; ++y) {
        const std::uint32_t k = grid.column(y, z);
        numbers.insert(k);
        CHECK(grid.columnCell(k) == std::array<int, 2>{y, z});
        if (dimension == 2) CHECK(k == static_cast<std::uint32_t>(y));
      }
    }
    CHECK(numbers.size() == columns);
    CHECK(*numbers.rbegin() == columns - 1);
    if (dimension == 3) {
      // Within the largest square of side 2^k in the corner, the curve steps from a column to
      // an adjacent one, so a run of columns is a compact bundle.
      int side = 1;
      while (2 * side <= std::min(dims[1], dims[2])) side *= 2;
      REQUIRE(side >= 8);
      int steps = 0;
      for (std::uint32_t k = 0; k + 1 < columns; ++k) {
        const auto a = grid.columnCell(k), b = grid.columnCell(k + 1);
        if (std::max({a[0], a[1], b[0], b[1]}) >= side) continue;
        CHECK(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) == 1);
        ++steps;
      }
      CHECK(steps == side * side - 1);
    }
  }
}

TEST_CASE("in 3D most tiles lie within one chunk, so that Newton's third law covers them",
          "[neighbor]") {
  // 32^3 particles at h = 1.3 dx: 32 chunks of about 1000 particles, each of about 9 columns
  // 32 spacings long, so that most pairs cross to another chunk whatever the order. With the
  // columns in rows of y (a chunk a flat sheet of them) 0.17 of the tiles lay within one chunk,
  // along the Hilbert curve 0.32 (on the 3D bench scene, 275k particles: 0.40 and 0.65).
  const double dx = 0.001;
  const Particles P = randomPatch(3, 32, dx, 5);
  NeighborRanges ranges;
  ranges.build(P, 3, 2.86 * dx);
  REQUIRE(ranges.clusters().chunks().size() >= 30);
  const double share = newtonShare(ranges.clusters());
  INFO("tiles within one chunk: " << share);
  CHECK(share > 0.28);
}

TEST_CASE("each thread takes a contiguous run of chunks of about equal work", "[neighbor]") {
  const double dx = 0.001;
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    const Particles P = randomPatch(dimension, dimension == 2 ? 200 : 32, dx, 7);
    NeighborRanges ranges;
    ranges.build(P, dimension, 2.86 * dx);
    const ClusterPairs& clusters = ranges.clusters();
    const auto& chunks = clusters.chunks();
    REQUIRE(chunks.size() >= 20);
    std::uint64_t total = 0, largest = 0;
    for (const ClusterPairs::Chunk& chunk : chunks) {
      total += chunk.rows, largest = std::max(largest, chunk.rows);
    }
    for (int threads = 1; threads <= 5; ++threads) {
      INFO(threads << " threads");
      std::int64_t next = 0;
      for (int t = 0; t < threads; ++t) {
        const ClusterPairs::ChunkRange r = clusters.threadChunks(t, threads);
        CHECK(r.begin == next);
        CHECK(r.end >= r.begin);
        std::uint64_t rows = 0;
        for (std::int64_t k = r.begin; k < r.end; ++k) rows += chunks[static_cast<size_t>(k)].rows;
        CHECK(static_cast<double>(rows) <= static_cast<double>(total) / threads + largest);
        next = r.end;
      }
      CHECK(next == static_cast<std::int64_t>(chunks.size()));
    }
  }
}
