#pragma once
#include <cstdint>

#include "state/system.h"

namespace sph {

// A digest of everything that the next step of a run reads: the particles (state_digest.h),
// the box, step and time step, the pair style and which types interact, and each fix's id,
// group, style and parameters. A run whose start finds the digest the last run left may
// continue from that run's forces and neighbour structures instead of recomputing them.
std::uint64_t runStateDigest(const System& system);

}  // namespace sph
