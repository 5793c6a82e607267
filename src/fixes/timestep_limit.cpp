#include "fixes/timestep_limit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

double TimestepLimit::stable(double cfl) const {
  return std::min({cfl * acoustic, cfl * force, 0.125 * viscous});
}

TimestepLimit timestepLimit(const System& system) {
  const Particles& P = system.particles;
  const PairSphParams& pair = *system.pair;
  const double cab = pair.artVisc ? pair.artVisc->soundSpeed : 0.0;
  constexpr double inf = std::numeric_limits<double>::infinity();
  TimestepLimit limit{inf, inf, inf, 0, 0};
  double maxSignal = 0.0, maxAcceleration = 0.0;
  for (std::size_t i = 0; i < P.owned(); ++i) {
    const double signal = std::max(P.soundSpeed[i], cab) + P.v[i].norm();
    if (signal > maxSignal) maxSignal = signal, limit.acousticParticle = i;
    const double a = P.f[i].norm() / P.mass[i];
    if (a > maxAcceleration) maxAcceleration = a, limit.forceParticle = i;
  }
  if (maxSignal > 0.0) limit.acoustic = pair.h / maxSignal;
  if (maxAcceleration > 0.0) limit.force = std::sqrt(pair.h / maxAcceleration);
  if (pair.laminarVisc) limit.viscous = pair.h * pair.h / pair.laminarVisc->nu;
  return limit;
}

}  // namespace sph
