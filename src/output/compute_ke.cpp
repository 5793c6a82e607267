#include "output/compute_ke.h"

#include <fmt/format.h>

#include "core/communicator.h"
#include "core/error.h"
#include "state/system.h"

namespace sph {

std::string ComputeKe::describe() const {
  return fmt::format("ke: kinetic energy (J) of group {}", group());
}

double ComputeKe::scalar(const System& system) const {
  const Particles& P = system.particles;
  double sum = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit()) sum += 0.5 * P.mass[i] * P.v[i].squaredNorm();
  }
  return world().sum(sum);
}

std::vector<double> ComputeKe::values(const System&) const {
  throw RunError(fmt::format("compute {}: ke gives one number, not one per particle", id()));
}

}  // namespace sph
