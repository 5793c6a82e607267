#include "particles/state_digest.h"

#include <bit>

namespace sph {

namespace {
// Word-wise FNV-1a with a final avalanche step per word (not cryptographic: it detects
// changes, it does not resist forgery).
struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(std::uint64_t w) {
    h = (h ^ w) * 0x100000001b3ull;
    h ^= h >> 29;
  }
  void add(double d) { add(std::bit_cast<std::uint64_t>(d)); }
};
}  // namespace

std::uint64_t particleStateDigest(const Particles& P) {
  Digest d;
  const size_t n = P.owned();
  d.add(static_cast<std::uint64_t>(n));
  for (size_t i = 0; i < n; ++i) {
    d.add(static_cast<std::uint64_t>(P.id[i]));
    d.add((static_cast<std::uint64_t>(static_cast<std::uint32_t>(P.type[i])) << 32) |
          P.groupMask[i]);
    for (int k = 0; k < 3; ++k) d.add(P.x[i][k]), d.add(P.v[i][k]);
    d.add(P.mass[i]), d.add(P.rho[i]), d.add(P.e[i]);
  }
  return d.h == 0 ? 1 : d.h;  // 0 means "none" to its users
}

}  // namespace sph
