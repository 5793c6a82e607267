#pragma once
#include <bit>
#include <cstdint>
#include <string_view>

#include "particles/particles.h"

namespace sph {

// Word-wise FNV-1a with an avalanche step per word: detects changes (it is not cryptographic).
struct DigestMixer {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(std::uint64_t w) {
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  void add(double d) { add(std::bit_cast<std::uint64_t>(d)); }
  void add(std::string_view s) {
    add(static_cast<std::uint64_t>(s.size()));
    for (char c : s) add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
  }
  // Never 0, which the digests' users take for "none".
  std::uint64_t value() const { return h == 0 ? 1 : h; }
};

// A 64-bit digest of the owned particles' persistent state (id, type, groups, x, v, mass, ρ,
// e, in memory order), bit for bit: equal digests mean, up to a hash collision, that nothing
// changed them. Derived fields (f, p, dρ/dt, ...) and ghosts are left out.
std::uint64_t particleStateDigest(const Particles& particles);

}  // namespace sph
