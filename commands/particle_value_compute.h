#pragma once
// What the computes without words share: the per-particle quantities (sph/rho/atom,
// sph/p/atom, sph/e/atom, sph/t/atom, ke/atom: one ComputeParticleValue each), ke and
// sph/integrity/atom.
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

// `compute ID GROUP STYLE` for another compute that takes no words: ComputeType built from
// the ID, the group's name and its bit.
template <typename ComputeType>
void addWordlessCompute(Session& session, const Args& args) {
  args.expectCount(4, 0, 0, "no arguments after " + args[3]);
  System& system = session.system();
  system.computes.push_back(
      std::make_unique<ComputeType>(args[1], args[2], *system.groups.bit(args[2])));
}

}  // namespace sph::commands
