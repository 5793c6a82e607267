#include "fixes/fix_nve_sph.h"

#include "run/run_context.h"

namespace sph {

void FixNveSph::initialIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  const double dt = context.dt();
  const bool continuity = context.config.continuity, energy = context.config.energy;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    if (!stationary_) {
      const Vec3 a = P.f[i] / P.mass[i];
      P.vHalf[i] = P.v[i] + 0.5 * dt * a;
      P.x[i] += dt * P.vHalf[i];
      P.v[i] += dt * a;
    }
    if (continuity) {
      P.rhoHalf[i] = P.rho[i] + 0.5 * dt * P.drho[i];
      P.rho[i] += dt * P.drho[i];
    }
    if (energy) {
      P.eHalf[i] = P.e[i] + 0.5 * dt * P.de[i];
      P.e[i] += dt * P.de[i];
    }
  }
}

void FixNveSph::finalIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  const double dt = context.dt();
  const bool continuity = context.config.continuity, energy = context.config.energy;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    if (!stationary_) P.v[i] = P.vHalf[i] + 0.5 * dt * P.f[i] / P.mass[i];
    if (continuity) P.rho[i] = P.rhoHalf[i] + 0.5 * dt * P.drho[i];
    if (energy) P.e[i] = P.eHalf[i] + 0.5 * dt * P.de[i];
  }
}

}  // namespace sph
