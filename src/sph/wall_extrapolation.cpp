// Adami, Hu & Adams (2012) wall states over the pair loop's cluster pairs: the traversal of
// pair_loop_impl.h with the sums a wall needs, and only the tiles that pair a wall with fluid.
#include "sph/wall_extrapolation.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "sph/force_loop.h"
#include "sph/kernels.h"

namespace sph {

namespace {
constexpr int kTile = ClusterPairs::kClusterSize;
constexpr int kSums = 5;  // Σ W, Σ p W, Σ ρ x_ab W (three components), over the fluid b

struct SortedArrays {
  const double *x0, *x1, *x2, *fluid, *p, *rho;
  double* sum[kSums];
};

// Adds the tile's pairs to a's sums, and with Newton's third law to b's: each side sums over
// its fluid partners only (`fluid` is 1 or 0), with x_ba = −x_ab.
template <typename Kernel>
void wallTile(const Kernel& kernel, double cut2, const SortedArrays& A, std::int64_t iStart,
              unsigned reach, const ClusterPairs::Window& w, bool newton,
              double (&acc)[kSums][kTile][kTile]) {
  constexpr bool z = Kernel::dimension == 3;
  double reaction[kSums][kTile] = {};
  for (unsigned bits = reach; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const std::int64_t a = iStart + i;
    const double xa = A.x0[a], ya = A.x1[a], za = z ? A.x2[a] : 0.0;
    const double fa = A.fluid[a], paW = fa * A.p[a], rhoaW = fa * A.rho[a];
#pragma omp simd simdlen(kTile)
    for (std::int64_t k = 0; k < kTile; ++k) {
      const std::int64_t b = w.first + k;
      const bool valid = (k >= w.lo) & (k < w.hi) & (!newton | (b > a));
      const double dx = xa - A.x0[b], dy = ya - A.x1[b], dz = z ? za - A.x2[b] : 0.0;
      const double r2 = dx * dx + dy * dy + dz * dz;
      // A select: W's polynomial far outside the support (padding) may overflow.
      const double kernelW = kernel.WInside(std::sqrt(r2));
      const double W = valid & (r2 < cut2) ? kernelW : 0.0;
      const double fbW = A.fluid[b] * W, rhobW = A.rho[b] * fbW;
      acc[0][i][k] += fbW;
      acc[1][i][k] += A.p[b] * fbW;
      acc[2][i][k] += rhobW * dx;
      acc[3][i][k] += rhobW * dy;
      acc[4][i][k] += rhobW * dz;
      reaction[0][k] += fa * W;
      reaction[1][k] += paW * W;
      reaction[2][k] -= rhoaW * W * dx;
      reaction[3][k] -= rhoaW * W * dy;
      reaction[4][k] -= rhoaW * W * dz;
    }
  }
  if (!newton) return;
  for (int k = w.lo; k < w.hi; ++k) {
    for (int s = 0; s < kSums; ++s) A.sum[s][w.first + k] += reaction[s][k];
  }
}

// Whether tile (i-cluster c, j-cluster j) pairs a wall with fluid: the other tiles add nothing.
bool wallFluidTile(const std::vector<std::uint8_t>& hasWall,
                   const std::vector<std::uint8_t>& hasFluid, std::uint32_t c, std::uint32_t j) {
  return (hasWall[c] & hasFluid[j]) | (hasFluid[c] & hasWall[j]);
}

// After a neighbour build: the fluid flags, the clusters that pair walls with fluid, the
// clusters their sums touch and the walls to set. Every array is filled whole here, so that
// lanes outside the touched clusters hold finite values (they are masked, and a masked NaN
// would still poison a product).
void planWalls(const Particles& P, const NeighborRanges& ranges, const WallExtrapolation& walls,
               WallExtrapolationArrays& A) {
  const ClusterPairs& pairs = ranges.clusters();
  const std::vector<std::uint32_t>& order = ranges.order();
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  const size_t entries = static_cast<size_t>(std::max<std::int64_t>(n, kTile));
  constexpr double kFar = 1e30;  // padding: far away and not fluid
  for (std::vector<double>* field : {&A.x0, &A.x1, &A.x2, &A.fluid, &A.p, &A.rho, &A.sumW, &A.sumP,
                                     &A.sumR0, &A.sumR1, &A.sumR2}) {
    field->assign(entries, 0.0);
  }
  std::fill(A.x0.begin() + n, A.x0.end(), kFar);
  std::fill(A.x1.begin() + n, A.x1.end(), kFar);
  std::fill(A.x2.begin() + n, A.x2.end(), kFar);
  A.walls.clear();
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[static_cast<size_t>(k)];
    A.fluid[k] = (P.groupMask[i] & walls.wallBits) == 0 ? 1.0 : 0.0;
    if (i < P.owned() && (P.groupMask[i] & walls.wallBit)) {
      A.walls.push_back(static_cast<std::uint32_t>(k));
    }
  }
  const size_t clusters = pairs.clusters();
  std::vector<std::uint8_t>&hasWall = A.hasWall, &hasFluid = A.hasFluid, touched(clusters, 0);
  hasWall.assign(clusters, 0), hasFluid.assign(clusters, 0);
  for (size_t c = 0; c < clusters; ++c) {
    for (std::uint32_t k = pairs.clusterStart(c); k < pairs.clusterStart(c + 1); ++k) {
      (A.fluid[k] != 0.0 ? hasFluid : hasWall)[c] = 1;
    }
  }
  A.activeClusters.assign(pairs.chunks().size(), {});
  for (size_t m = 0; m < pairs.chunks().size(); ++m) {
    const ClusterPairs::Chunk& chunk = pairs.chunks()[m];
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      bool active = false;
      for (std::uint32_t t = pairs.tileBegin(c); t < pairs.tileEnd(c); ++t) {
        const std::uint32_t j = chunk.tiles[t];
        if (!wallFluidTile(hasWall, hasFluid, c, j)) continue;
        active = true;
        touched[j] = 1;
      }
      if (active) A.activeClusters[m].push_back(c), touched[c] = 1;
    }
  }
  A.touchedClusters.clear();
  for (std::uint32_t c = 0; c < clusters; ++c) {
    if (touched[c]) A.touchedClusters.push_back(c);
  }
  A.generation = ranges.generation();
  A.wallBit = walls.wallBit, A.wallBits = walls.wallBits;
}

// The sums over the active clusters' wall–fluid tiles, chunk by chunk as the pair loop takes
// them (a chunk's reactions stay within it).
template <typename Kernel>
void sumWallPairs(const Kernel& kernel, const ClusterPairs& pairs, const SortedArrays& S,
                  const WallExtrapolationArrays& A, std::int64_t entries) {
  const double cut2 = kernel.support() * kernel.support();
#pragma omp parallel firstprivate(kernel)
  {
    const ClusterPairs::ChunkRange share =
        pairs.threadChunks(omp_get_thread_num(), omp_get_num_threads());
    for (std::int64_t m = share.begin; m < share.end; ++m) {
      const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(m)];
      for (const std::uint32_t c : A.activeClusters[static_cast<size_t>(m)]) {
        const std::int64_t iStart = pairs.clusterStart(c);
        const int iLength = static_cast<int>(pairs.clusterStart(c + 1) - iStart);
        double acc[kSums][kTile][kTile] = {};
        for (std::uint32_t t = pairs.tileBegin(c); t < pairs.tileEnd(c); ++t) {
          const std::uint32_t j = chunk.tiles[t];
          // Tiles without walls or without fluid add nothing (their j-cluster is not gathered).
          if (!wallFluidTile(A.hasWall, A.hasFluid, c, j)) continue;
          const ClusterPairs::Window w = pairs.window(j, entries);
          wallTile(kernel, cut2, S, iStart, chunk.reach[t], w, t < pairs.newtonEnd(c), acc);
        }
        for (int s = 0; s < kSums; ++s) {
          for (int i = 0; i < iLength; ++i) {
            double total = 0.0;
            for (int k = 0; k < kTile; ++k) total += acc[s][i][k];
            S.sum[s][iStart + i] += total;
          }
        }
      }
    }
  }
}

template <typename Kernel>
void extrapolate(Particles& P, const NeighborRanges& ranges, const Kernel& kernel,
                 const WallExtrapolation& walls, WallExtrapolationArrays& A) {
  constexpr bool z = Kernel::dimension == 3;
  const ClusterPairs& pairs = ranges.clusters();
  const std::vector<std::uint32_t>& order = ranges.order();
  if (A.generation != ranges.generation() || A.wallBit != walls.wallBit ||
      A.wallBits != walls.wallBits) {
    planWalls(P, ranges, walls, A);
  }
  const std::int64_t entries = static_cast<std::int64_t>(A.x0.size());
  const auto px = P.x.pointers();
  const std::int64_t touched = static_cast<std::int64_t>(A.touchedClusters.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t m = 0; m < touched; ++m) {
    const std::uint32_t c = A.touchedClusters[static_cast<size_t>(m)];
    for (std::uint32_t k = pairs.clusterStart(c); k < pairs.clusterStart(c + 1); ++k) {
      const std::uint32_t i = order[k];
      A.x0[k] = px[0][i], A.x1[k] = px[1][i];
      if constexpr (z) A.x2[k] = px[2][i];
      A.p[k] = P.p[i], A.rho[k] = P.rho[i];
      A.sumW[k] = A.sumP[k] = A.sumR0[k] = A.sumR1[k] = A.sumR2[k] = 0.0;
    }
  }
  const SortedArrays sorted{
      A.x0.data(),
      A.x1.data(),
      A.x2.data(),
      A.fluid.data(),
      A.p.data(),
      A.rho.data(),
      {A.sumW.data(), A.sumP.data(), A.sumR0.data(), A.sumR1.data(), A.sumR2.data()}};
  sumWallPairs(kernel, pairs, sorted, A, entries);
  const EosParams& eos = walls.eos;
  const Vec3 g = walls.gravity;
  const std::int64_t count = static_cast<std::int64_t>(A.walls.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t m = 0; m < count; ++m) {
    const std::uint32_t k = A.walls[static_cast<size_t>(m)];
    const std::uint32_t i = order[k];
    double p = eos.p0;
    if (A.sumW[k] > 0.0) {
      const double body = g[0] * A.sumR0[k] + g[1] * A.sumR1[k] + g[2] * A.sumR2[k];
      p = std::max(eos.p0, (A.sumP[k] + body) / A.sumW[k]);
    }
    const double rho = densityAtPressure(eos, p);
    replaceDensity(P, i, rho);
    const PressureState state = evaluateEos(eos, rho, 0.0);
    P.p[i] = state.p, P.soundSpeed[i] = state.soundSpeed;
  }
}
}  // namespace

void extrapolateWallStates(Particles& particles, const NeighborRanges& ranges,
                           const PairSphParams& pair, int dimension, const WallExtrapolation& walls,
                           WallExtrapolationArrays& arrays) {
  withKernel(pair.kernel, dimension, pair.h,
             [&](const auto& kernel) { extrapolate(particles, ranges, kernel, walls, arrays); });
}

}  // namespace sph
