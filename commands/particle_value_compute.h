#pragma once
// What the per-particle quantity computes share (sph/rho/atom, sph/p/atom, sph/e/atom,
// ke/atom): no arguments, and one ComputeParticleValue.
#include <fmt/format.h>

#include <memory>

#include "app/session.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

// `compute ID GROUP STYLE` (the compute command has checked ID, GROUP and STYLE).
inline void addParticleValueCompute(Session& session, const Args& args,
                                    const ParticleQuantity& quantity) {
  args.expectCount(4, 0, 0, fmt::format("no arguments after {}", quantity.style));
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeParticleValue>(
      args[1], args[2], *system.groups.bit(args[2]), quantity));
}

}  // namespace sph::commands
