#include "run/run_state_digest.h"

#include "particles/state_digest.h"

namespace sph {

std::uint64_t runStateDigest(const System& system) {
  DigestMixer m;
  m.add(particleStateDigest(system.particles));
  for (int d = 0; d < 3; ++d) m.add(system.box.lo[d]), m.add(system.box.hi[d]);
  m.add(static_cast<std::uint64_t>(system.step));
  m.add(system.dt);
  if (system.pair) {
    const PairSphParams& p = *system.pair;
    m.add(static_cast<std::uint64_t>(p.kernel)), m.add(p.h);
    m.add(static_cast<std::uint64_t>(p.artVisc.has_value()));
    if (p.artVisc) {
      m.add(p.artVisc->alpha), m.add(p.artVisc->beta), m.add(p.artVisc->soundSpeed);
      m.add(p.artVisc->eta2);
    }
    m.add(static_cast<std::uint64_t>(p.tensCorr.has_value()));
    if (p.tensCorr) m.add(p.tensCorr->epsilon), m.add(p.tensCorr->deltaP.value_or(-1.0));
    m.add(static_cast<std::uint64_t>(p.laminarVisc.has_value()));
    if (p.laminarVisc) m.add(p.laminarVisc->nu);
  }
  for (bool interacts : system.interacts) m.add(static_cast<std::uint64_t>(interacts));
  for (const auto& fix : system.fixes) {
    m.add(fix->id()), m.add(fix->group()), m.add(fix->style()), m.add(fix->describe());
  }
  return m.value();
}

}  // namespace sph
