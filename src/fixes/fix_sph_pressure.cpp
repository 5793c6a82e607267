#include "fixes/fix_sph_pressure.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "run/run_context.h"

namespace sph {

std::string FixSphPressure::describe() const {
  switch (eos_.kind) {
    case EosKind::Tait:
      return fmt::format("sph/pressure Tait B = {} Pa, rho0 = {} kg/m^3, gamma = {}, P0 = {} Pa",
                         eos_.B, eos_.rho0, eos_.gamma, eos_.p0);
    case EosKind::Relativ:
      return fmt::format("sph/pressure relativ B = {} Pa, rho0 = {} kg/m^3, P0 = {} Pa", eos_.B,
                         eos_.rho0, eos_.p0);
    case EosKind::Absolut:
      return fmt::format("sph/pressure absolut B = {} m^2/s^2", eos_.B);
    case EosKind::IdealGas:
      return fmt::format("sph/pressure idealgas gamma = {}", eos_.gamma);
  }
  return "sph/pressure";
}

void FixSphPressure::contribute(PhysicsConfig& config) const {
  if (eos_.kind == EosKind::IdealGas) config.energy = true;
}

void FixSphPressure::preForce(RunContext& context) {
  Particles& P = context.system.particles;
  const bool bounded = eos_.kind == EosKind::Tait || eos_.kind == EosKind::Relativ;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  std::int64_t bad = -1;  // the first particle with a density out of range
#pragma omp parallel for schedule(static) reduction(max : bad)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    const double rho = P.rho[i];
    if (!(rho > 0.0) || (bounded && (rho < 0.5 * eos_.rho0 || rho > 2.0 * eos_.rho0))) {
      bad = std::max(bad, n - i);  // max of n - i picks the smallest index
      continue;
    }
    const PressureState state = evaluateEos(eos_, rho, P.e[i]);
    P.p[i] = state.p;
    P.soundSpeed[i] = state.soundSpeed;
  }
  if (bad > 0) {
    const size_t i = static_cast<size_t>(n - bad);
    throw RunError(fmt::format(
        "step {}: particle {} has density {:.6g} kg/m^3, outside {} (fix {} {}); reduce the "
        "time step or raise the sound speed",
        context.system.step, P.id[i], P.rho[i],
        bounded ? fmt::format("[{}, {}]", 0.5 * eos_.rho0, 2.0 * eos_.rho0)
                : std::string("(0, inf)"),
        id(), describe()));
  }
}

}  // namespace sph
