#include "fixes/fix_nve_sph.h"

#include "run/run_context.h"

namespace sph {

namespace {
// The kick-drift step of the moving particles, per component: a 2D scene does no z work.
template <int Dim>
void kickDrift(Particles& P, double dt, std::uint32_t bit) {
  const auto x = P.x.pointers(), v = P.v.pointers(), f = P.f.pointers();
  const auto vHalf = P.vHalf.pointers();
  const double* mass = P.mass.data();
  const std::uint32_t* mask = P.groupMask.data();
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(mask[i] & bit)) continue;
    for (int d = 0; d < Dim; ++d) {
      const double a = f[d][i] / mass[i];
      vHalf[d][i] = v[d][i] + 0.5 * dt * a;
      x[d][i] += dt * vHalf[d][i];
      v[d][i] += dt * a;
    }
  }
}

template <int Dim>
void finalKick(Particles& P, double dt, std::uint32_t bit) {
  const auto v = P.v.pointers(), f = P.f.pointers(), vHalf = P.vHalf.pointers();
  const double* mass = P.mass.data();
  const std::uint32_t* mask = P.groupMask.data();
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(mask[i] & bit)) continue;
    for (int d = 0; d < Dim; ++d) v[d][i] = vHalf[d][i] + 0.5 * dt * f[d][i] / mass[i];
  }
}
}  // namespace

void FixNveSph::initialIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  const double dt = context.dt();
  const bool continuity = context.config.continuity, energy = context.config.energy;
  if (!stationary_) {
    P.dimension() == 2 ? kickDrift<2>(P, dt, groupBit()) : kickDrift<3>(P, dt, groupBit());
  }
  if (!continuity && !energy) return;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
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
  if (!stationary_) {
    P.dimension() == 2 ? finalKick<2>(P, dt, groupBit()) : finalKick<3>(P, dt, groupBit());
  }
  if (!continuity && !energy) return;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    if (continuity) P.rho[i] = P.rhoHalf[i] + 0.5 * dt * P.drho[i];
    if (energy) P.e[i] = P.eHalf[i] + 0.5 * dt * P.de[i];
  }
}

}  // namespace sph
