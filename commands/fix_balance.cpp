// fix ID GROUP balance N THRESH shift DIMS NITER STOPTHRESH
#include "fixes/fix_balance.h"

#include "commands/balance_args.h"
#include "commands/commands.h"
#include "commands/fix_support.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 6, 6, "N THRESH shift DIMS NITER STOPTHRESH after balance");
  BalanceSchedule schedule;
  const std::int64_t every = args.positiveInteger(4, "N, a positive number of steps");
  if (every > 1000000000) args.fail(4, "N, at most 1e9 steps");
  schedule.every = static_cast<int>(every);
  schedule.params = balanceParams(session, args, 5);
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixBalance>(t.id, t.group, t.groupBit, schedule));
}
}  // namespace

Entry fixBalanceEntry() {
  return {EntryKind::FixStyle,
          "balance",
          "rebalance the MPI subdomains during a run",
          "fix ID GROUP balance N THRESH shift DIMS NITER STOPTHRESH",
          R"help(Does what the balance command does (see help balance) during a run: at its start
and then at the first neighbour-list rebuild after every N steps, when particles change
ranks anyway. The group is not used (as in LAMMPS). On one MPI rank it does nothing.

Example:
  fix lb all balance 500 1.1 shift x 20 1.02)help",
          run};
}

}  // namespace sph::commands
