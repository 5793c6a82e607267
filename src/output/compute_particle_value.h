#pragma once
#include <string>
#include <vector>

#include "particles/particles.h"
#include "state/compute.h"

namespace sph {

// One quantity of a particle, as a per-particle compute reports it.
struct ParticleQuantity {
  const char* style;        // the compute style: sph/rho/atom
  const char* description;  // what it is, with units: "density rho (kg/m^3)"
  double (*value)(const Particles& particles, size_t i);
};

// The quantities of the per-particle computes.
extern const ParticleQuantity kDensityAtom;        // sph/rho/atom: rho
extern const ParticleQuantity kPressureAtom;       // sph/p/atom: p
extern const ParticleQuantity kEnergyAtom;         // sph/e/atom: LAMMPS's esph, m e (J)
extern const ParticleQuantity kTemperatureAtom;    // sph/t/atom: e/cv
extern const ParticleQuantity kKineticEnergyAtom;  // ke/atom: 1/2 m v^2 (J)

// `compute ID G STYLE` of a per-particle quantity: its value for every owned particle of the
// group, 0 outside it.
class ComputeParticleValue : public Compute {
 public:
  ComputeParticleValue(std::string id, std::string group, std::uint32_t groupBit,
                       const ParticleQuantity& quantity)
      : Compute(std::move(id), std::move(group), groupBit), quantity_(quantity) {}
  std::string style() const override { return quantity_.style; }
  std::string describe() const override;
  bool perParticle() const override { return true; }
  // Per-particle only: throws RunError.
  double scalar(const System& system) const override;
  std::vector<double> values(const System& system) const override;

 private:
  const ParticleQuantity& quantity_;
};

}  // namespace sph
