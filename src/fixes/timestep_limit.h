#pragma once
#include <cstddef>
#include <cstdint>

#include "app/system.h"

namespace sph {

// The stable time step of the current state (Monaghan 1992 §10.3, Morris et al. 1997 eq. 10):
//   acoustic  h / max_a (c_a + |v_a|)   with c_a the larger of the EOS sound speed and artVisc's
//   CAB force     sqrt(h / max_a |f_a/m_a|) viscous   h² / ν                    (laminarVisc only;
//   the factor 1/8 goes with CFL)
// Each with the particle that sets it, for messages.
struct TimestepLimit {
  double acoustic = 0.0, force = 0.0, viscous = 0.0;
  std::int64_t acousticId = 0, forceId = 0;  // the particles that set them
  // The smallest of the three, scaled: acoustic and force by cfl, viscous by 0.125.
  double stable(double cfl) const;
};

// Over the particles of every rank (collective).
TimestepLimit timestepLimit(const System& system);

}  // namespace sph
