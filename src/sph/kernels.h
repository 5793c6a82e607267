#pragma once
#include <cmath>
#include <numbers>

#include "sph/pair_sph_params.h"

namespace sph {

// SPH kernels as small value types: W(r), and gradFactor(r) = (1/r) dW/dr so that
// ∇_a W_ab = gradFactor(r_ab) * (x_a - x_b) with no division in the pair loop. Support 2h,
// normalised so that ∫ W dV = 1 in DIM dimensions.

// Cubic B-spline, Monaghan & Lattanzio (1985) eq. (2.6), q = r/h:
//   W = σ/h^d [1 - 3/2 q² + 3/4 q³]  (0 ≤ q < 1),  σ/h^d [1/4 (2 - q)³]  (1 ≤ q < 2)
// with σ = 10/(7π) in 2D and 1/π in 3D.
template <int Dim>
struct CubicSplineKernel {
  static constexpr int dimension = Dim;
  double h, invH, norm;
  explicit CubicSplineKernel(double smoothing)
      : h(smoothing),
        invH(1.0 / smoothing),
        norm((Dim == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi) /
             std::pow(smoothing, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r * invH < 2.0 ? WInside(r) : 0.0; }
  // (1/r) dW/dr: dW/dq = -3q + 9/4 q² (q < 1), -3/4 (2 - q)² (q < 2).
  double gradFactor(double r) const { return r * invH < 2.0 ? gradFactorInside(r) : 0.0; }
  // The same for 0 < r < 2h without the range check (the pair loop masks r < 2h itself),
  // written as selects without branches so that the pair loop vectorises (both pieces are
  // computed; the unused one is discarded).
  double WInside(double r) const {
    const double q = r * invH, s = 2.0 - q;
    const double inner = norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double outer = norm * 0.25 * s * s * s;
    return q < 1.0 ? inner : outer;
  }
  double gradFactorInside(double r) const {
    const double q = r * invH, s = 2.0 - q;
    const double scale = norm * invH * invH;
    const double inner = scale * (-3.0 + 2.25 * q), outer = -scale * 0.75 * s * s / q;
    return q < 1.0 ? inner : outer;
  }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 table 1), support 2h, q = r/h:
//   W = α_d (1 - q/2)^4 (2q + 1) for q < 2, α_d = 7/(4π h²) in 2D, 21/(16π h³) in 3D.
// dW/dq = -5 q (1 - q/2)³, so (1/r) dW/dr = -5 α_d/h² (1 - q/2)³ has no 1/q singularity.
template <int Dim>
struct WendlandKernel {
  static constexpr int dimension = Dim;
  double h, invH, norm;
  explicit WendlandKernel(double smoothing)
      : h(smoothing),
        invH(1.0 / smoothing),
        norm((Dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi)) /
             std::pow(smoothing, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r * invH < 2.0 ? WInside(r) : 0.0; }
  double gradFactor(double r) const { return r * invH < 2.0 ? gradFactorInside(r) : 0.0; }
  // The same for r < 2h, without the range check (the pair loop masks r < 2h itself).
  double WInside(double r) const {
    const double q = r * invH, t = 1.0 - 0.5 * q, t2 = t * t;
    return norm * t2 * t2 * (2.0 * q + 1.0);
  }
  double gradFactorInside(double r) const {
    // One multiply-add for t (0.5/h folds into a constant): the pair loop is bound by its
    // multiplications.
    const double t = 1.0 - r * (0.5 * invH);
    return -5.0 * norm * invH * invH * t * t * t;
  }
};

// Wendland C4 (Wendland 1995; Dehnen & Aly 2012 table 1), support 2h, q = r/h:
//   W = α_d (1 - q/2)^6 (35/12 q² + 3q + 1) for q < 2,
//   α_d = 9/(4π h²) in 2D, 495/(256π h³) in 3D.
// dW/dq = -(14/3) α_d q (1 + 5q/2)(1 - q/2)^5, so (1/r) dW/dr = -(14/3) α_d/h² (1 + 5q/2)
// (1 - q/2)^5, without a 1/q singularity. Smoother than C2, and so less prone to pairing at
// large neighbour numbers (Dehnen & Aly 2012, section 2.3).
template <int Dim>
struct WendlandC4Kernel {
  static constexpr int dimension = Dim;
  double h, invH, norm;
  explicit WendlandC4Kernel(double smoothing)
      : h(smoothing),
        invH(1.0 / smoothing),
        norm((Dim == 2 ? 9.0 / (4.0 * std::numbers::pi) : 495.0 / (256.0 * std::numbers::pi)) /
             std::pow(smoothing, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r * invH < 2.0 ? WInside(r) : 0.0; }
  double gradFactor(double r) const { return r * invH < 2.0 ? gradFactorInside(r) : 0.0; }
  // The same for r < 2h, without the range check (the pair loop masks r < 2h itself).
  double WInside(double r) const {
    const double q = r * invH, t = 1.0 - 0.5 * q, t2 = t * t;
    return norm * t2 * t2 * t2 * ((35.0 / 12.0 * q + 3.0) * q + 1.0);
  }
  double gradFactorInside(double r) const {
    const double q = r * invH, t = 1.0 - 0.5 * q, t2 = t * t;
    return -(14.0 / 3.0) * norm * invH * invH * (1.0 + 2.5 * q) * t2 * t2 * t;
  }
};

// Quintic spline (Morris, Fox & Zhu 1997, eq. 26), written for sph's support 2h: Morris's
// smoothing length is h_M = 2h/3 (his support is 3 h_M), s = r/h_M = 1.5 r/h:
//   W = σ/h_M^d [(3 - s)⁵ - 6 (2 - s)⁵ + 15 (1 - s)⁵], each bracket only where positive,
//   σ = 7/(478π) in 2D, 1/(120π) in 3D.
// dW/ds = -5 σ/h_M^d f(s), f = (3 - s)⁴ - 6 (2 - s)⁴ + 15 (1 - s)⁴, and f/s is the polynomial
// 24 - 24 s² + 10 s³ for s < 1, so (1/r) dW/dr = -5 σ/h_M^(d+2) f/s has no 1/s singularity at
// the centre. The widest of the kernels per h: at the same support it has the fewest neighbours
// inside its central peak, so it needs h of 1.5-2 spacings like Wendland C4.
template <int Dim>
struct QuinticSplineKernel {
  static constexpr int dimension = Dim;
  double h, invH, norm;
  explicit QuinticSplineKernel(double smoothing)
      : h(smoothing),
        invH(1.5 / smoothing),  // 1/h_M
        norm((Dim == 2 ? 7.0 / (478.0 * std::numbers::pi) : 1.0 / (120.0 * std::numbers::pi)) /
             std::pow(smoothing / 1.5, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r * invH < 3.0 ? WInside(r) : 0.0; }
  double gradFactor(double r) const { return r * invH < 3.0 ? gradFactorInside(r) : 0.0; }
  // The same for r < 2h, without the range check (the pair loop masks r < 2h itself), as
  // selects so that the loop vectorises.
  double WInside(double r) const {
    const double s = r * invH, t3 = 3.0 - s, t2 = s < 2.0 ? 2.0 - s : 0.0,
                 t1 = s < 1.0 ? 1.0 - s : 0.0;
    const double t3s = t3 * t3, t2s = t2 * t2, t1s = t1 * t1;
    return norm * (t3s * t3s * t3 - 6.0 * t2s * t2s * t2 + 15.0 * t1s * t1s * t1);
  }
  double gradFactorInside(double r) const {
    const double s = r * invH, t3 = 3.0 - s, t2 = s < 2.0 ? 2.0 - s : 0.0;
    const double t3s = t3 * t3, t2s = t2 * t2;
    const double inner = (10.0 * s - 24.0) * s * s + 24.0;
    const double outer = (t3s * t3s - 6.0 * t2s * t2s) / s;
    return -5.0 * norm * invH * invH * (s < 1.0 ? inner : outer);
  }
};

// Lucy (1977), the kernel of LAMMPS's SPH package, support s = 2h, q = r/s:
//   W = σ/s^d (1 + 3q)(1 - q)³ for q < 1, σ = 5/π in 2D, 105/(16π) in 3D.
// dW/dq = -12 q (1 - q)², so (1/r) dW/dr = -12 σ/s^(d+2) (1 - q)², without a 1/q singularity.
template <int Dim>
struct LucyKernel {
  static constexpr int dimension = Dim;
  double h, invH, norm;
  explicit LucyKernel(double smoothing)
      : h(smoothing),
        invH(1.0 / smoothing),
        norm((Dim == 2 ? 5.0 / std::numbers::pi : 105.0 / (16.0 * std::numbers::pi)) /
             std::pow(2.0 * smoothing, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r * invH < 2.0 ? WInside(r) : 0.0; }
  double gradFactor(double r) const { return r * invH < 2.0 ? gradFactorInside(r) : 0.0; }
  // The same for r < 2h, without the range check (the pair loop masks r < 2h itself).
  double WInside(double r) const {
    const double q = 0.5 * r * invH, t = 1.0 - q;
    return norm * (1.0 + 3.0 * q) * t * t * t;
  }
  double gradFactorInside(double r) const {
    const double t = 1.0 - 0.5 * r * invH;
    return -3.0 * norm * invH * invH * t * t;
  }
};

// The quadric kernel of LAMMPS's sph/rhosum, for its summation density only: support s = 2h,
// q = r/s, W = σ/s^d (1 − q²)⁴ for q < 1, σ = 1/∫(1 − q²)⁴ dV over the unit ball: 5/π in 2D,
// 2.1541870227086614782 in 3D (LAMMPS's constants).
template <int Dim>
struct QuadricKernel {
  static constexpr int dimension = Dim;
  double h, invSupport2, norm;
  explicit QuadricKernel(double smoothing)
      : h(smoothing),
        invSupport2(0.25 / (smoothing * smoothing)),
        norm((Dim == 2 ? 5.0 / std::numbers::pi : 2.1541870227086614782) /
             std::pow(2.0 * smoothing, Dim)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const { return r < 2.0 * h ? WInside(r) : 0.0; }
  double WInside(double r) const {
    const double t = 1.0 - r * r * invSupport2;
    return norm * t * t * t * t;
  }
};

// Calls f(kernel) with the concrete kernel for (kind, dimension): the one place a run picks
// its kernel type, so every loop after it is specialised at compile time.
template <typename F>
decltype(auto) withKernel(KernelKind kind, int dimension, double h, F&& f) {
  if (dimension == 2) {
    if (kind == KernelKind::Wendland) return f(WendlandKernel<2>(h));
    if (kind == KernelKind::WendlandC4) return f(WendlandC4Kernel<2>(h));
    if (kind == KernelKind::QuinticSpline) return f(QuinticSplineKernel<2>(h));
    if (kind == KernelKind::Lucy) return f(LucyKernel<2>(h));
    return f(CubicSplineKernel<2>(h));
  }
  if (kind == KernelKind::Wendland) return f(WendlandKernel<3>(h));
  if (kind == KernelKind::WendlandC4) return f(WendlandC4Kernel<3>(h));
  if (kind == KernelKind::QuinticSpline) return f(QuinticSplineKernel<3>(h));
  if (kind == KernelKind::Lucy) return f(LucyKernel<3>(h));
  return f(CubicSplineKernel<3>(h));
}

// W(r) for a kernel chosen at run time (set-up code, not loops).
inline double kernelValue(KernelKind kind, int dimension, double h, double r) {
  return withKernel(kind, dimension, h, [r](const auto& k) { return k.W(r); });
}

}  // namespace sph
