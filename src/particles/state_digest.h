#pragma once
#include <cstdint>

#include "particles/particles.h"

namespace sph {

// A 64-bit digest of the owned particles' persistent state (id, type, groups, x, v, mass, ρ,
// e, in memory order), bit for bit: equal digests mean, up to a hash collision, that nothing
// changed them. Derived fields (f, p, dρ/dt, ...) and ghosts are left out.
std::uint64_t particleStateDigest(const Particles& particles);

}  // namespace sph
