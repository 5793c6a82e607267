#pragma once
// The kernel gradient correction's L (Bonet & Lok 1999) of every particle, summed pair by pair
// over all others, for the tests against the pass that the pair loop runs
// (sph/gradient_correction.h).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "particles/particles.h"
#include "sph/gradient_correction.h"
#include "sph/kernels.h"

namespace sph::test {

// M_a = −Σ_b V_b F_ab x_ab x_abᵀ over every particle b ≠ a (owned and ghosts) within 2h,
// V_b = m_b/ρ_b, in the scene's dimensions (z's row and column the identity's in 2D). In plain
// doubles and only within 2h: the tests' code runs at -O0 in the sanitizer build, where an
// Eigen expression per pair of this all-pairs sum took most of a minute.
inline Eigen::Matrix3d momentMatrix(const Particles& P, size_t a, KernelKind kernel, int dimension,
                                    double h) {
  double m[3][3] = {};
  const double reach2 = 4.0 * h * h;
  const auto x = P.x.pointers();
  withKernel(kernel, dimension, h, [&](const auto& k) {
    for (size_t b = 0; b < P.size(); ++b) {
      if (b == a) continue;
      double d[3] = {x[0][a] - x[0][b], x[1][a] - x[1][b],
                     dimension == 3 ? x[2][a] - x[2][b] : 0.0};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= reach2) continue;
      const double w = P.mass[b] / P.rho[b] * k.gradFactor(std::sqrt(r2));
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] -= w * d[i] * d[j];
      }
    }
  });
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) M(i, j) = m[i][j];
  }
  if (dimension == 2) M(2, 2) = 1.0;
  return M;
}

// The smallest eigenvalue of the symmetric M (2D: its upper 2 × 2 block), in closed form:
// the quadratic's root, or the trigonometric solution of the cubic (Smith 1961).
inline double smallestEigenvalue(const Eigen::Matrix3d& M, int dimension) {
  if (dimension == 2) {
    const double mean = 0.5 * (M(0, 0) + M(1, 1)), half = 0.5 * (M(0, 0) - M(1, 1));
    return mean - std::sqrt(half * half + M(0, 1) * M(0, 1));
  }
  const double q = M.trace() / 3.0;
  const Eigen::Matrix3d shifted = M - q * Eigen::Matrix3d::Identity();
  const double p = std::sqrt(shifted.squaredNorm() / 6.0);
  if (p == 0.0) return q;
  const double r = std::clamp((shifted / p).determinant() / 2.0, -1.0, 1.0);
  return q + 2.0 * p * std::cos(std::acos(r) / 3.0 + 2.0 * M_PI / 3.0);
}

// L_a = M_a⁻¹, or the identity where M_a's smallest eigenvalue (of the scene's dimensions) is
// not above kGradientCorrectionMinEigenvalue; `corrected` says which.
inline Eigen::Matrix3d correctionByHand(const Particles& P, size_t a, KernelKind kernel,
                                        int dimension, double h, bool* corrected = nullptr) {
  const Eigen::Matrix3d M = momentMatrix(P, a, kernel, dimension, h);
  const bool yes = smallestEigenvalue(M, dimension) > kGradientCorrectionMinEigenvalue;
  if (corrected) *corrected = yes;
  return yes ? Eigen::Matrix3d(M.inverse()) : Eigen::Matrix3d::Identity();
}

inline std::vector<Eigen::Matrix3d> correctionsByHand(const Particles& P, KernelKind kernel,
                                                      int dimension, double h) {
  std::vector<Eigen::Matrix3d> L(P.size());
  for (size_t a = 0; a < P.size(); ++a) L[a] = correctionByHand(P, a, kernel, dimension, h);
  return L;
}

// ½ L of sorted entry k from the packed arrays (xx, yy, xy[, zz, xz, yz]) as a matrix (2D: z's
// the identity's half).
inline Eigen::Matrix3d packedHalfL(const PairArrays& A, int dimension, size_t k) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h(0, 0) = A.halfL[0][k], h(1, 1) = A.halfL[1][k], h(0, 1) = h(1, 0) = A.halfL[2][k];
  h(2, 2) = 0.5;
  if (dimension == 3) {
    h(2, 2) = A.halfL[3][k];
    h(0, 2) = h(2, 0) = A.halfL[4][k];
    h(1, 2) = h(2, 1) = A.halfL[5][k];
  }
  return h;
}

}  // namespace sph::test
