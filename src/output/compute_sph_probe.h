#pragma once
#include <string>
#include <vector>

#include "output/particle_fields.h"
#include "particles/particles.h"
#include "state/compute.h"

namespace sph {

// What `compute ID G sph/probe X Y Z [FIELD]` says, validated: a point in box units (metres)
// and a one-component particle field (p by default).
struct ComputeSphProbeParams {
  Vec3 point = Vec3::Zero();
  const ParticleFieldInfo* field = nullptr;
};

// The value of a particle field at a fixed point, interpolated from the particles of group G
// with the kernel and H of the current pair_style sph and normalised by the kernel sum
// (Shepard):
//   q(x) = sum_b V_b q_b W(|x - x_b|) / sum_b V_b W(|x - x_b|),  V_b = m_b / rho_b.
// The normalisation makes a probe on a wall or a free surface, where the support is only
// partly filled, read the value of the particles it reaches rather than a fraction of it.
// The way experiments' pressure gauges are modelled in SPH validation (e.g. SPHERIC test 2).
// A probe no particle of G reaches (within 2H) reads 0: no fluid, no gauge pressure.
class ComputeSphProbe : public Compute {
 public:
  ComputeSphProbe(std::string id, std::string group, std::uint32_t groupBit,
                  ComputeSphProbeParams params)
      : Compute(std::move(id), std::move(group), groupBit), params_(params) {}
  std::string style() const override { return "sph/probe"; }
  std::string describe() const override;
  bool perParticle() const override { return false; }
  // Throws RunError without a pair_style sph.
  double scalar(const System& system) const override;
  // Not per-particle: throws RunError.
  std::vector<double> values(const System& system) const override;

 private:
  ComputeSphProbeParams params_;
};

}  // namespace sph
