#pragma once
#include <cmath>

namespace sph {

enum class EosKind { Tait, Relativ, Absolut, IdealGas };

// `fix sph/pressure` parameters. Tait (Monaghan 1994; Batchelor 1967):
//   P = B ((ρ/ρ0)^γ − 1) + P0,   c² = dP/dρ = B γ/ρ0 (ρ/ρ0)^(γ−1)
// relativ: P = B (ρ/ρ0 − 1) + P0, c² = B/ρ0;  absolut: P = B ρ, c² = B;
// idealgas: P = (γ − 1) ρ e, c² = γ (γ − 1) e.
struct EosParams {
  EosKind kind = EosKind::Tait;
  double B = 0.0;
  double rho0 = 0.0;
  double gamma = 7.0;
  double p0 = 0.0;
};

struct PressureState {
  double p;
  double soundSpeed;
};

// Tait with γ = 7 (water), by multiplication: std::pow is a visible share of a step, and a
// loop calling it does not vectorise.
inline PressureState evaluateTait7(const EosParams& eos, double rho) {
  const double ratio = rho / eos.rho0, r2 = ratio * ratio;
  const double powered = r2 * r2 * r2 * ratio;
  return {eos.B * (powered - 1.0) + eos.p0, std::sqrt(7.0 * eos.B / eos.rho0 * powered / ratio)};
}

inline PressureState evaluateEos(const EosParams& eos, double rho, double e) {
  switch (eos.kind) {
    case EosKind::Tait: {
      if (eos.gamma == 7.0) return evaluateTait7(eos, rho);
      const double ratio = rho / eos.rho0;
      const double powered = std::pow(ratio, eos.gamma);
      return {eos.B * (powered - 1.0) + eos.p0,
              std::sqrt(eos.B * eos.gamma / eos.rho0 * powered / ratio)};
    }
    case EosKind::Relativ:
      return {eos.B * (rho / eos.rho0 - 1.0) + eos.p0, std::sqrt(eos.B / eos.rho0)};
    case EosKind::Absolut:
      return {eos.B * rho, std::sqrt(eos.B)};
    case EosKind::IdealGas:
      return {(eos.gamma - 1.0) * rho * e,
              std::sqrt(std::max(0.0, eos.gamma * (eos.gamma - 1.0) * e))};
  }
  return {0.0, 0.0};
}

// The sound speed at the reference density (for time-step limits and δ-SPH).
inline double referenceSoundSpeed(const EosParams& eos) {
  switch (eos.kind) {
    case EosKind::Tait:
      return std::sqrt(eos.B * eos.gamma / eos.rho0);
    case EosKind::Relativ:
      return std::sqrt(eos.B / eos.rho0);
    case EosKind::Absolut:
      return std::sqrt(eos.B);
    case EosKind::IdealGas:
      return 0.0;
  }
  return 0.0;
}

}  // namespace sph
