#include "output/compute_particle_value.h"

#include <fmt/format.h>

#include "core/error.h"
#include "state/system.h"

namespace sph {

const ParticleQuantity kDensityAtom{"sph/rho/atom", "density rho (kg/m^3)",
                                    [](const Particles& P, size_t i) { return P.rho[i]; }};
const ParticleQuantity kPressureAtom{"sph/p/atom", "pressure p (Pa)",
                                     [](const Particles& P, size_t i) { return P.p[i]; }};
// LAMMPS's SPH package keeps the internal energy of the particle, esph = m e.
const ParticleQuantity kEnergyAtom{"sph/e/atom", "internal energy m e (J)",
                                   [](const Particles& P, size_t i) { return P.mass[i] * P.e[i]; }};
// T = e/cv, as LAMMPS's compute sph/t/atom (0 where cv <= 0, which set and read_data refuse).
const ParticleQuantity kTemperatureAtom{
    "sph/t/atom", "temperature e/cv",
    [](const Particles& P, size_t i) { return P.cv[i] > 0.0 ? P.e[i] / P.cv[i] : 0.0; }};
const ParticleQuantity kKineticEnergyAtom{
    "ke/atom", "kinetic energy m v^2 / 2 (J)",
    [](const Particles& P, size_t i) { return 0.5 * P.mass[i] * P.v[i].squaredNorm(); }};

std::string ComputeParticleValue::describe() const {
  return fmt::format("{}: per-particle {} of group {}", quantity_.style, quantity_.description,
                     group());
}

double ComputeParticleValue::scalar(const System&) const {
  throw RunError(fmt::format("compute {}: {} gives one value per particle", id(), quantity_.style));
}

std::vector<double> ComputeParticleValue::values(const System& system) const {
  const Particles& P = system.particles;
  std::vector<double> out(P.owned(), 0.0);
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit()) out[i] = quantity_.value(P, i);
  }
  return out;
}

}  // namespace sph
