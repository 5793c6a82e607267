#pragma once
#include <cstddef>
#include <cstdint>

#include "state/system.h"

namespace sph {

// The stable time step of the current state (Monaghan 1992 §10.3, Morris et al. 1997 eq. 10,
// Cleary & Monaghan 1999 §3):
//   acoustic    h / max_a (c_a + |v_a|), c_a the larger of the EOS sound speed and artVisc's CAB
//   force       sqrt(h / max_a |f_a/m_a|)
//   viscous     h² / ν   (laminarVisc only)
//   conduction  h² / D   (heatConduction only)
// acoustic and force with the particle that sets them, for messages.
// The integrator's limit against the state at rest, as a CFL of h/c0: the largest fixed step
// at which share/validation/timestep's dam break ran to its end was 0.44 h/c0, 0.45 blew up.
inline constexpr double kIntegratorCfl = 0.4;
struct TimestepLimit {
  double acoustic = 0.0, force = 0.0, viscous = 0.0, conduction = 0.0;
  std::int64_t acousticId = 0, forceId = 0;  // the particles that set them
  // The smallest, scaled: acoustic and force by cfl, viscous and conduction by 0.125.
  double stable(double cfl) const;
};

// Over the particles of every rank (collective).
TimestepLimit timestepLimit(const System& system);

}  // namespace sph
