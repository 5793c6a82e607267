#include "fixes/fix_balance.h"

#include <fmt/format.h>

#include "sph/physics_config.h"

namespace sph {

std::string FixBalance::describe() const {
  const BalanceParams& p = schedule_.params;
  std::string dims;
  for (int d = 0; d < 3; ++d) {
    if (p.dims[static_cast<size_t>(d)]) dims += "xyz"[d];
  }
  return fmt::format(
      "balance every {} steps above imbalance {}: shift {}, {} bisection steps, "
      "stop within {}",
      schedule_.every, p.threshold, dims, p.iterations, p.stopThreshold);
}

void FixBalance::contribute(PhysicsConfig& config) const {
  config.balance = schedule_;
}

}  // namespace sph
