#include "run/run_state_digest.h"

#include "particles/state_digest.h"

namespace sph {

std::uint64_t runStateDigest(const System& system) {
  DigestMixer m;
  m.add(particleStateDigest(system.particles));
  for (int d = 0; d < 3; ++d) m.add(system.box.lo[d]), m.add(system.box.hi[d]);
  m.add(static_cast<std::uint64_t>(system.step));
  m.add(system.dt);
  if (system.pair) m.add(system.pair->describe());
  for (bool interacts : system.interacts) m.add(static_cast<std::uint64_t>(interacts));
  for (const auto& fix : system.fixes) {
    m.add(fix->id()), m.add(fix->group()), m.add(fix->style()), m.add(fix->describe());
  }
  return m.value();
}

}  // namespace sph
