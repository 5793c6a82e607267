#pragma once
#include <optional>
#include <string>
#include <vector>

namespace sph {

enum class KernelKind { CubicSpline, Wendland, Lucy };
// The kernel's name as pair_style writes it: "cubicspline", "wendland" or "lucy".
const char* kernelName(KernelKind kernel);

// Monaghan (1992) artificial viscosity Π_ab = (-α c μ + β μ²)/ρ̄ for approaching pairs, with
// μ = H v·r/(r² + η²). `eta2` is η² itself (it is added to r²).
struct ArtificialViscosity {
  double alpha = 0.0;
  double beta = 0.0;
  double soundSpeed = 0.0;  // c_ab
  double eta2 = 0.0;
  std::string describe() const;  // the pair_style words, every number exact
  std::string explain() const;   // named values with units, for info
};

// Monaghan (2000) tensile correction R f^n with f = W(r)/W(Δp), n = 4.
struct TensileCorrection {
  double epsilon = 0.0;
  std::optional<double> deltaP;  // default: the lattice's nearest spacing
  std::string describe() const;
  std::string explain() const;
};

// Morris, Fox & Zhu (1997) laminar viscosity with kinematic viscosity nu (m²/s).
struct LaminarViscosity {
  double nu = 0.0;
  std::string describe() const;
  std::string explain() const;
};

// Heat conduction with diffusivity D (m²/s): e diffuses as ∂e/∂t = D ∇²e, in the SPH form of
// Cleary & Monaghan (1999, J. Comput. Phys. 148:227, eq. 8) with (ρ_a + ρ_b)/(ρ_a ρ_b) in place of
// 4/(ρ_a + ρ_b). `lammpsForm` is LAMMPS's pair style sph/heatconduction instead, which diffuses
// each particle's energy m e with the weight 2 m_a m_b/(m_a + m_b): the same for equal masses.
struct HeatConduction {
  double diffusivity = 0.0;
  bool lammpsForm = false;
  std::string describe() const;
  std::string explain() const;
};

// Everything `pair_style sph` says, validated.
struct PairSphParams {
  KernelKind kernel = KernelKind::Wendland;
  double h = 0.0;  // smoothing length; the kernel support is 2h
  std::optional<ArtificialViscosity> artVisc;
  std::optional<TensileCorrection> tensCorr;
  std::optional<LaminarViscosity> laminarVisc;
  std::optional<HeatConduction> heatConduction;
  // The kernel, h and each term's words: what info, the state description and the run-state
  // digest record, so that a new term is described in one place.
  std::string describe() const;
  // One line per optional term, its values named and with units (info).
  std::vector<std::string> explainTerms() const;
};

}  // namespace sph
