// The kernel gradient correction's matrices over the pair loop's cluster pairs (the
// traversal of pair_loop_impl.h with the sums of M), or over an index list.
#include "sph/gradient_correction.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <type_traits>

#include "parallel/domain_exchange.h"
#include "sph/kernels.h"

namespace sph {

namespace {
constexpr int kTile = ClusterPairs::kClusterSize;

// ½ L from M (xx, yy, xy[, zz, xz, yz]) into `half`, as selects so that a loop over particles
// vectorises. M's smallest eigenvalue is above τ exactly where M − τ I is positive definite,
// which Sylvester's criterion tells from its leading principal minors (all positive): no
// eigenvalue is computed. A NaN or an infinity in M fails a comparison (or makes a minor NaN):
// no correction.
template <int Dim>
[[gnu::always_inline]] inline bool halfOf(const double* m, double* half) {
  constexpr double tau = kGradientCorrectionMinEigenvalue;
  const double xx = m[0], yy = m[1], xy = m[2];
  const double axx = xx - tau, ayy = yy - tau;
  const double minor2 = axx * ayy - xy * xy;
  if constexpr (Dim == 2) {
    const bool on = (axx > 0.0) & (minor2 > 0.0);
    const double inverse = 0.5 / (xx * yy - xy * xy);
    half[0] = on ? yy * inverse : 0.5;
    half[1] = on ? xx * inverse : 0.5;
    half[2] = on ? -xy * inverse : 0.0;
    return on;
  } else {
    const double zz = m[3], xz = m[4], yz = m[5], azz = zz - tau;
    const double minor3 =
        axx * (ayy * azz - yz * yz) - xy * (xy * azz - yz * xz) + xz * (xy * yz - ayy * xz);
    const bool on = (axx > 0.0) & (minor2 > 0.0) & (minor3 > 0.0);
    const double cxx = yy * zz - yz * yz, cyy = xx * zz - xz * xz, czz = xx * yy - xy * xy;
    const double cxy = xz * yz - xy * zz, cxz = xy * yz - xz * yy, cyz = xy * xz - xx * yz;
    const double inverse = 0.5 / (xx * cxx + xy * cxy + xz * cxz);
    half[0] = on ? cxx * inverse : 0.5;
    half[1] = on ? cyy * inverse : 0.5;
    half[2] = on ? cxy * inverse : 0.0;
    half[3] = on ? czz * inverse : 0.5;
    half[4] = on ? cxz * inverse : 0.0;
    half[5] = on ? cyz * inverse : 0.0;
    return on;
  }
}

// M's sums over the cluster pairs into `M` (sorted positions): a gets V_b (−F) x_ab x_abᵀ, and
// with Newton's third law b gets V_a times the same.
template <typename Kernel>
void sumMoments(const Kernel& kernel, const ClusterPairs& pairs, const double* const* x,
                const double* V, std::int64_t entries, double* const* M) {
  constexpr bool z = Kernel::dimension == 3;
  constexpr int kM = z ? 6 : 3;
  const double cut2 = kernel.support() * kernel.support();
  const double *x0 = x[0], *x1 = x[1], *x2 = z ? x[2] : nullptr;
#pragma omp parallel firstprivate(kernel)
  {
    const ClusterPairs::ChunkRange share =
        pairs.threadChunks(omp_get_thread_num(), omp_get_num_threads());
    for (std::int64_t n = share.begin; n < share.end; ++n) {
      const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(n)];
      const std::int64_t s0 = pairs.clusterStart(chunk.firstCluster);
      const std::int64_t s1 = pairs.clusterStart(chunk.endCluster);
      for (int c = 0; c < kM; ++c) std::fill(M[c] + s0, M[c] + s1, 0.0);
      for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
        const std::int64_t iStart = pairs.clusterStart(c);
        const int iLength = static_cast<int>(pairs.clusterStart(c + 1) - iStart);
        double acc[kM][kTile][kTile] = {};
        for (std::uint32_t t = pairs.tileBegin(c); t < pairs.tileEnd(c); ++t) {
          const bool newton = t < pairs.newtonEnd(c);
          const ClusterPairs::Window w = pairs.window(chunk.tiles[t], entries);
          const std::int64_t window = w.first;
          const int lo = w.lo, hi = w.hi;
          double reaction[kM][kTile] = {};
          for (unsigned bits = chunk.reach[t]; bits != 0; bits &= bits - 1) {
            const int i = std::countr_zero(bits);
            const std::int64_t a = iStart + i;
            const double xa = x0[a], ya = x1[a], za = z ? x2[a] : 0.0, Va = V[a];
#pragma omp simd simdlen(kTile)
            for (std::int64_t k = 0; k < kTile; ++k) {
              const std::int64_t b = window + k;
              const bool valid = (k >= lo) & (k < hi) & (!newton | (b > a));
              const double dx = xa - x0[b], dy = ya - x1[b], dz = z ? za - x2[b] : 0.0;
              const double r2 = dx * dx + dy * dy + dz * dz;
              // A select: the polynomial far outside the support (padding) may overflow.
              const double F = kernel.gradFactorInside(std::sqrt(r2));
              const double w = valid & (r2 < cut2) ? -F : 0.0;
              const double wb = w * V[b], wa = w * Va;
              const double xx = dx * dx, yy = dy * dy, xy = dx * dy;
              acc[0][i][k] += wb * xx, acc[1][i][k] += wb * yy, acc[2][i][k] += wb * xy;
              reaction[0][k] += wa * xx, reaction[1][k] += wa * yy, reaction[2][k] += wa * xy;
              if constexpr (z) {
                const double zz = dz * dz, xz = dx * dz, yz = dy * dz;
                acc[3][i][k] += wb * zz, acc[4][i][k] += wb * xz, acc[5][i][k] += wb * yz;
                reaction[3][k] += wa * zz, reaction[4][k] += wa * xz, reaction[5][k] += wa * yz;
              }
            }
          }
          if (newton) {
            // Only the cluster's own lanes: the others may belong to a chunk another thread sums.
            for (int k = lo; k < hi; ++k) {
              for (int m = 0; m < kM; ++m) M[m][window + k] += reaction[m][k];
            }
          }
        }
        for (int m = 0; m < kM; ++m) {
          for (int i = 0; i < iLength; ++i) {
            double s = 0.0;
            for (int k = 0; k < kTile; ++k) s += acc[m][i][k];
            M[m][iStart + i] += s;
          }
        }
      }
    }
  }
}

// ½ L from M at entries 0 .. n - 1.
template <int Dim>
void invertAll(const double* const* M, std::int64_t n, double* const* half) {
  constexpr int components = Dim == 3 ? 6 : 3;
#pragma omp parallel for simd schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    double m[components], h[components];
    for (int c = 0; c < components; ++c) m[c] = M[c][k];
    halfOf<Dim>(m, h);
    for (int c = 0; c < components; ++c) half[c][k] = h[c];
  }
}

void invert(const double* const* M, int dimension, std::int64_t n, double* const* half) {
  if (dimension == 2) {
    invertAll<2>(M, n, half);
  } else {
    invertAll<3>(M, n, half);
  }
}

std::vector<double*> pointers(std::array<std::vector<double>, 6>& fields, int components) {
  std::vector<double*> out;
  for (int c = 0; c < components; ++c) out.push_back(fields[static_cast<size_t>(c)].data());
  return out;
}
}  // namespace

bool halfCorrection(const double* m, int dimension, double* half) {
  return dimension == 2 ? halfOf<2>(m, half) : halfOf<3>(m, half);
}

void computeGradientCorrection(const Particles& P, const NeighborRanges& ranges,
                               const PairSphParams& pair, int dimension, PairArrays& A) {
  const int components = dimension == 3 ? 6 : 3;
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  const std::int64_t entries = A.view.entries;
  for (int c = 0; c < components; ++c) A.moments[static_cast<size_t>(c)].resize(P.size());
  const std::vector<double*> M = pointers(A.moments, components),
                             half = pointers(A.halfL, components);
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    sumMoments(kernel, ranges.clusters(), A.view.x, A.view.volume, entries, M.data());
  });
  invert(M.data(), dimension, n, half.data());
  if (P.ghosts() == 0) return;
  // The ghosts' own sums miss the partners beyond the halo: each takes its source's L, in the
  // store's order (the moments' arrays now hold ½ L by particle).
  const std::vector<std::uint32_t>& order = ranges.order();
  const size_t owned = P.owned();
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[static_cast<size_t>(k)];
    if (i < owned) {
      for (int c = 0; c < components; ++c) M[c][i] = half[c][k];
    }
  }
  refreshGhostValues(P, M);
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[static_cast<size_t>(k)];
    if (i >= owned) {
      for (int c = 0; c < components; ++c) half[c][k] = M[c][i];
    }
  }
}

void computeGradientCorrection(const Particles& P, const NeighborList& list,
                               const PairSphParams& pair, int dimension, PairArrays& A) {
  const int components = dimension == 3 ? 6 : 3;
  const std::int64_t owned = static_cast<std::int64_t>(P.owned());
  const std::vector<double*> half = pointers(A.halfL, components);
  const double *x0 = A.view.x[0], *x1 = A.view.x[1], *x2 = A.view.x[2], *V = A.view.volume;
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    constexpr bool z = std::decay_t<decltype(kernel)>::dimension == 3;
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t a = 0; a < owned; ++a) {
      double m[6] = {}, h[6];
      for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
        const std::uint32_t b = *it;
        const double dx = x0[a] - x0[b], dy = x1[a] - x1[b], dz = z ? x2[a] - x2[b] : 0.0;
        const double w = -kernel.gradFactor(std::sqrt(dx * dx + dy * dy + dz * dz)) * V[b];
        m[0] += w * dx * dx, m[1] += w * dy * dy, m[2] += w * dx * dy;
        if constexpr (z) m[3] += w * dz * dz, m[4] += w * dx * dz, m[5] += w * dy * dz;
      }
      halfCorrection(m, dimension, h);
      for (int c = 0; c < components; ++c) half[c][a] = h[c];
    }
  });
  refreshGhostValues(P, half);
}

}  // namespace sph
