// Summation density over cluster pairs: the pair loop's traversal (pair_loop_impl.h) with one
// field, so that the kernel sums vectorise and need no index list.
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "sph/force_loop.h"
#include "sph/kernels.h"

namespace sph {

namespace {
constexpr int kTile = ClusterPairs::kClusterSize;

// Σ_b m_b W_ab over the cluster pairs, self excluded, into `sum` (sorted positions), with
// Newton's third law inside each chunk as the pair loop has it.
template <typename Kernel>
void sumOverClusters(const Kernel& kernel, const ClusterPairs& pairs, const double* x0,
                     const double* x1, const double* x2, const double* m, std::int64_t entries,
                     double* sum) {
  constexpr bool z = Kernel::dimension == 3;
  const double cut2 = kernel.support() * kernel.support();
#pragma omp parallel firstprivate(kernel)
  {
    const ClusterPairs::ChunkRange share =
        pairs.threadChunks(omp_get_thread_num(), omp_get_num_threads());
    for (std::int64_t n = share.begin; n < share.end; ++n) {
      const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(n)];
      const std::int64_t s0 = pairs.clusterStart(chunk.firstCluster);
      const std::int64_t s1 = pairs.clusterStart(chunk.endCluster);
      for (std::int64_t a = s0; a < s1; ++a) sum[a] = 0.0;
      for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
        const std::int64_t iStart = pairs.clusterStart(c);
        const int iLength = static_cast<int>(pairs.clusterStart(c + 1) - iStart);
        double acc[kTile][kTile] = {};
        for (std::uint32_t t = pairs.tileBegin(c); t < pairs.tileEnd(c); ++t) {
          const bool newton = t < pairs.newtonEnd(c);
          const ClusterPairs::Window w = pairs.window(chunk.tiles[t], entries);
          const std::int64_t window = w.first;
          const int lo = w.lo, hi = w.hi;
          double reaction[kTile] = {};
          for (unsigned bits = chunk.reach[t]; bits != 0; bits &= bits - 1) {
            const int i = std::countr_zero(bits);
            const std::int64_t a = iStart + i;
            const double xa = x0[a], ya = x1[a], za = z ? x2[a] : 0.0, ma = m[a];
            double* const row = acc[i];
#pragma omp simd simdlen(kTile)
            for (std::int64_t k = 0; k < kTile; ++k) {
              const std::int64_t b = window + k;
              const bool valid = (k >= lo) & (k < hi) & (!newton | (b > a));
              const double dx = xa - x0[b], dy = ya - x1[b], dz = z ? za - x2[b] : 0.0;
              const double r2 = dx * dx + dy * dy + dz * dz;
              // A select: W's polynomial far outside the support (padding) may overflow.
              const double w = kernel.WInside(std::sqrt(r2));
              const double inside = valid & (r2 < cut2) ? w : 0.0;
              row[k] += m[b] * inside;
              reaction[k] += ma * inside;
            }
          }
          if (newton) {
            for (int k = lo; k < hi; ++k) sum[window + k] += reaction[k];
          }
        }
        for (int i = 0; i < iLength; ++i) {
          double s = 0.0;
          for (int k = 0; k < kTile; ++k) s += acc[i][k];
          sum[iStart + i] += s;
        }
      }
    }
  }
}

// A particle of a type outside `types` (empty: all) enters massless, so that it adds to no
// sum, and keeps its density.
template <typename Kernel>
void clusterDensity(Particles& P, const NeighborRanges& ranges, const Kernel& kernel,
                    std::uint32_t groupBit, SummationArrays& A,
                    const std::vector<std::uint8_t>& types) {
  const auto summed = [&](std::uint32_t i) {
    return types.empty() || types[static_cast<size_t>(P.type[i])] != 0;
  };
  const std::vector<std::uint32_t>& order = ranges.order();
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  // Whole windows of kTile entries: padding far away and massless, as the pair loop's. The
  // sums need no zeroing: each chunk clears its own.
  const size_t entries = static_cast<size_t>(std::max<std::int64_t>(n, kTile));
  constexpr double kFar = 1e30;
  constexpr bool z = Kernel::dimension == 3;
  for (std::vector<double>* field : {&A.x0, &A.x1, &A.m, &A.sum}) field->resize(entries);
  if constexpr (z) A.x2.resize(entries);
  for (size_t k = static_cast<size_t>(n); k < entries; ++k) {
    A.x0[k] = A.x1[k] = kFar, A.m[k] = 0.0;
    if constexpr (z) A.x2[k] = kFar;
  }
  double *x0 = A.x0.data(), *x1 = A.x1.data(), *x2 = z ? A.x2.data() : nullptr, *m = A.m.data();
  const auto px = P.x.pointers();
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[static_cast<size_t>(k)];
    x0[k] = px[0][i], x1[k] = px[1][i], m[k] = summed(i) ? P.mass[i] : 0.0;
    if constexpr (z) x2[k] = px[2][i];
  }
  const double* sum = A.sum.data();
  sumOverClusters(kernel, ranges.clusters(), x0, x1, x2, m, static_cast<std::int64_t>(entries),
                  A.sum.data());
  const double w0 = kernel.W(0.0);
  const size_t owned = P.owned();
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[static_cast<size_t>(k)];
    if (i < owned && (P.groupMask[i] & groupBit) && summed(i)) {
      replaceDensity(P, i, P.mass[i] * w0 + sum[k]);
    }
  }
}
}  // namespace

void summationDensity(Particles& P, const NeighborRanges& ranges, const PairSphParams& pair,
                      int dimension, std::uint32_t groupBit, bool quadricKernel,
                      SummationArrays& arrays, const std::vector<std::uint8_t>& types) {
  if (quadricKernel) {
    if (dimension == 2) {
      clusterDensity(P, ranges, QuadricKernel<2>(pair.h), groupBit, arrays, types);
    } else {
      clusterDensity(P, ranges, QuadricKernel<3>(pair.h), groupBit, arrays, types);
    }
    return;
  }
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    clusterDensity(P, ranges, kernel, groupBit, arrays, types);
  });
}

void summationDensity(Particles& P, const NeighborRanges& ranges, const PairSphParams& pair,
                      int dimension, std::uint32_t groupBit, bool quadricKernel) {
  SummationArrays arrays;
  summationDensity(P, ranges, pair, dimension, groupBit, quadricKernel, arrays);
}

}  // namespace sph
