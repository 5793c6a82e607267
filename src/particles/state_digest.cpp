#include "particles/state_digest.h"

namespace sph {

std::uint64_t particleStateDigest(const Particles& P) {
  DigestMixer d;
  const size_t n = P.owned();
  d.add(static_cast<std::uint64_t>(n));
  for (size_t i = 0; i < n; ++i) {
    d.add(static_cast<std::uint64_t>(P.id[i]));
    d.add((static_cast<std::uint64_t>(static_cast<std::uint32_t>(P.type[i])) << 32) |
          P.groupMask[i]);
    for (int k = 0; k < 3; ++k) d.add(P.x[i][k]), d.add(P.v[i][k]);
    d.add(P.mass[i]), d.add(P.rho[i]), d.add(P.e[i]), d.add(P.cv[i]);
  }
  return d.value();
}

}  // namespace sph
