#pragma once
#include <optional>

namespace sph {

enum class KernelKind { CubicSpline, Wendland };

// Monaghan (1992) artificial viscosity Π_ab = (-α c μ + β μ²)/ρ̄ for approaching pairs, with
// μ = H v·r/(r² + η²). `eta2` is η² itself (it is added to r²).
struct ArtificialViscosity {
  double alpha = 0.0;
  double beta = 0.0;
  double soundSpeed = 0.0;  // c_ab
  double eta2 = 0.0;
};

// Monaghan (2000) tensile correction R f^n with f = W(r)/W(Δp), n = 4.
struct TensileCorrection {
  double epsilon = 0.0;
  std::optional<double> deltaP;  // default: the lattice's nearest spacing
};

// Morris, Fox & Zhu (1997) laminar viscosity with kinematic viscosity nu (m²/s).
struct LaminarViscosity {
  double nu = 0.0;
};

// Everything `pair_style sph` says, validated.
struct PairSphParams {
  KernelKind kernel = KernelKind::Wendland;
  double h = 0.0;  // smoothing length; the kernel support is 2h
  std::optional<ArtificialViscosity> artVisc;
  std::optional<TensileCorrection> tensCorr;
  std::optional<LaminarViscosity> laminarVisc;
};

}  // namespace sph
