#pragma once
// What the computes without words share: the per-particle quantities (sph/rho/atom,
// sph/p/atom, sph/e/atom, sph/t/atom, ke/atom: one ComputeParticleValue each), ke and
// sph/integrity/atom.
#include <memory>

#include "app/session.h"
#include "output/compute_particle_value.h"
#include "shell/args.h"

namespace sph::commands {

// `compute ID GROUP STYLE` for a compute that takes no words (the compute command has checked
// ID, GROUP and STYLE): ComputeType built from the ID, the group's name and bit, and `extra`.
template <typename ComputeType, typename... Extra>
void addWordlessCompute(Session& session, const Args& args, const Extra&... extra) {
  args.expectCount(4, 0, 0, "no arguments after " + args[3]);
  System& system = session.system();
  system.computes.push_back(
      std::make_unique<ComputeType>(args[1], args[2], *system.groups.bit(args[2]), extra...));
}

// A per-particle quantity compute (sph/rho/atom, ...): one ComputeParticleValue.
inline void addParticleValueCompute(Session& session, const Args& args,
                                    const ParticleQuantity& quantity) {
  addWordlessCompute<ComputeParticleValue>(session, args, quantity);
}

}  // namespace sph::commands
