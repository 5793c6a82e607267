// balance THRESH shift DIMS NITER STOPTHRESH
#include <fmt/format.h>

#include "app/session.h"
#include "commands/balance_args.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "run/run_checks.h"
#include "run/run_state_digest.h"

namespace sph::commands {

namespace {
std::string cutsText(const Decomposition& D, int dimension) {
  std::string out;
  for (int d = 0; d < dimension; ++d) {
    if (D.grid()[d] == 1) continue;
    out += fmt::format("{}{}", out.empty() ? "" : "; ", "xyz"[d]);
    for (double c : D.cuts(d)) out += fmt::format(" {:.4g}", c);
  }
  return out.empty() ? "none" : out;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 5, 5, kBalanceUsage);
  requireBox(session, args);
  const BalanceParams params = balanceParams(session, args, 1);
  System& s = session.system();
  const Communicator& comm = world();
  // A run after this one may still continue from the forces of the last (its neighbours are
  // built anew where particles changed hands).
  NeighborBuildRecord& record = s.lastBuild;
  const bool current =
      !comm.any(!(record.stateDigest != 0 && record.stateDigest == runStateDigest(s)));
  const double minWidth = s.pair ? listCutoff(s) : 0.0;
  const BalanceOutcome outcome =
      balanceShift(s.particles, s.decomposition, s.box, s.dimension, params, minWidth, comm);
  if (outcome.moved) {
    record.positions = VectorField(s.dimension);
    record.stateDigest = current ? runStateDigest(s) : 0;
  }
  session.log().message(fmt::format(
      "balance: imbalance {:.4g} -> {:.4g} (max over mean particles of {} rank{}){}; cuts {}",
      outcome.before, outcome.after, comm.size(), comm.size() == 1 ? "" : "s",
      outcome.moved ? "" : ", cuts unchanged", cutsText(s.decomposition, s.dimension)));
}
}  // namespace

Entry balanceEntry() {
  return {EntryKind::Command,
          "balance",
          "move the subdomain cuts to even out the particles",
          "balance THRESH shift DIMS NITER STOPTHRESH",
          R"help(On several MPI ranks, moves the cuts between subdomains (see processors) along
the directions DIMS (x, y, z or several: xy) so that each slab of subdomains holds an
equal share of the particles, then hands the particles to their new ranks, as LAMMPS's
balance shift does. For scenes whose fluid fills only part of the box (a dam break).

  THRESH      balance only when the imbalance, the most particles on a rank over the mean,
              is above this (>= 1; 1 always balances)
  DIMS        the directions, in the order they are cut
  NITER       bisection steps for each cut (1 to 1000)
  STOPTHRESH  a cut stops early once its slabs are within this factor of an even share

Each direction is balanced over whole slabs (the grid stays a grid), so a corner-filling
scene balanced along x and y may keep some imbalance. Every subdomain stays at least the
neighbour cutoff wide. It prints the imbalance before and after and the new cuts (as
fractions of the box). On one rank there is nothing to balance. fix balance does the same
every N steps during a run.

Example:
  balance 1.1 shift x 20 1.02)help",
          run};
}

}  // namespace sph::commands
