#pragma once
#include <string>

#include "parallel/balance_params.h"
#include "state/fix.h"

namespace sph {

// fix ID GROUP balance N THRESH shift DIMS NITER STOPTHRESH: the balance command every N
// steps of a run, at the first neighbour-list rebuild from then on (when particles change
// ranks anyway), and at the start of each run. The group is not used (as in LAMMPS).
class FixBalance : public Fix {
 public:
  FixBalance(std::string id, std::string group, std::uint32_t bit, BalanceSchedule schedule)
      : Fix(std::move(id), std::move(group), bit), schedule_(schedule) {}
  std::string style() const override { return "balance"; }
  std::string describe() const override;
  void contribute(PhysicsConfig& config) const override;

 private:
  BalanceSchedule schedule_;
};

}  // namespace sph
