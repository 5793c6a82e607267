#include "fixes/timestep_limit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/communicator.h"

namespace sph {

double TimestepLimit::stable(double cfl) const {
  return std::min({cfl * acoustic, cfl * force, 0.125 * viscous, 0.125 * conduction});
}

TimestepLimit timestepLimit(const System& system) {
  const Particles& P = system.particles;
  const PairSphParams& pair = *system.pair;
  const double cab = pair.artVisc ? pair.artVisc->soundSpeed : 0.0;
  constexpr double inf = std::numeric_limits<double>::infinity();
  TimestepLimit limit{inf, inf, inf, inf, 0, 0};
  double maxSignal = 0.0, maxAcceleration = 0.0;
  for (std::size_t i = 0; i < P.owned(); ++i) {
    const double signal = std::max(P.soundSpeed[i], cab) + P.v[i].norm();
    if (signal > maxSignal) maxSignal = signal, limit.acousticId = P.id[i];
    const double a = P.f[i].norm() / P.mass[i];
    if (a > maxAcceleration) maxAcceleration = a, limit.forceId = P.id[i];
  }
  const Communicator& comm = world();
  if (comm.parallel()) {
    // The largest over all ranks, and the particle of the lowest rank that has it.
    const auto global = [&](double& local, std::int64_t& id) {
      const double largest = comm.max(local);
      const int from = comm.firstWith(local == largest);
      id = std::stoll(comm.broadcast(std::to_string(id), from));
      local = largest;
    };
    global(maxSignal, limit.acousticId);
    global(maxAcceleration, limit.forceId);
  }
  if (maxSignal > 0.0) limit.acoustic = pair.h / maxSignal;
  if (maxAcceleration > 0.0) limit.force = std::sqrt(pair.h / maxAcceleration);
  if (pair.laminarVisc) limit.viscous = pair.h * pair.h / pair.laminarVisc->nu;
  if (pair.heatConduction) limit.conduction = pair.h * pair.h / pair.heatConduction->diffusivity;
  return limit;
}

}  // namespace sph
