#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/capacity_bytes.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "parallel/balance_params.h"
#include "state/system.h"

namespace sph {

// Owns the neighbour structures of a run and decides when to rebuild them (neigh_modify every
// N delay M check yes|no: with check, only when some particle has moved more than half the
// skin since the last build). A rebuild wraps periodic coordinates, shrink-wraps `s`
// boundaries, reorders the owned particles by cell for memory locality, makes the periodic
// ghosts and, at cutoff 2h + skin, builds the cluster pairs that the pair loop reads (without
// the pairs of types that do not interact, pair_coeff) and, only where the scene needs it, the
// index list, for fixes that read neighbours (summation density, Shepard, shifting). The positions
// and step of the last build live in System::lastBuild, so that they outlast the run.
class NeighborManager {
 public:
  // listForFixes: a fix reads the list; ghostsForFixes: a fix reads neighbours before the
  // forces (updateDensity), so the ghosts are refreshed for it after the particles move.
  void configure(double support, double skin, bool listForFixes, bool ghostsForFixes) {
    support_ = support, skin_ = skin;
    needList_ = listForFixes;
    ghostsForFixes_ = ghostsForFixes;
  }
  // fix balance: rebalance the subdomains at rebuilds on this schedule (several MPI ranks).
  void setBalance(const std::optional<BalanceSchedule>& balance) { balance_ = balance; }
  void rebuild(System& system);
  // The first build of a run: where the state is exactly as the last run left it (the same
  // runStateDigest and cutoff), the structures of that run's last build are rebuilt from its
  // positions (System::lastBuild), so the run continues as if it had never stopped;
  // otherwise a fresh rebuild. Returns true when it continues.
  bool start(System& system);
  // Whether start() rebuilt the last run's neighbour structures (false where it continued
  // from the forces only, after a restart file read on another decomposition).
  bool neighborsReplayed() const { return neighborsReplayed_; }
  // Records in System::lastBuild that the run leaves the state here (at the end of a run or
  // at an interrupt between steps), or, with valid false, that it must not be continued.
  void finish(System& system, bool valid) const;
  // Rebuilds when due (neigh_modify every, delay and check, the check against
  // `largestMove2`, the largest squared move since the last build, which the run's check after
  // the move finds), otherwise refreshes the ghosts; returns true on a rebuild. beforeRebuild,
  // if given, is called just before one.
  bool update(System& system, bool force, double largestMove2,
              const std::function<void()>& beforeRebuild = {});
  bool hasList() const { return needList_; }
  const NeighborList& list() const { return list_; }  // empty unless hasList()
  const NeighborRanges& ranges() const { return ranges_; }
  // The reordering of the owned particles by the last rebuild (see Particles::permuteOwned).
  const std::vector<std::uint32_t>& lastPermutation() const { return lastPermutation_; }
  // Candidate pairs the pair loop visits (the list's length when it uses the list).
  double candidatePairs() const;
  std::int64_t builds() const { return builds_; }
  double skin() const { return skin_; }
  // The bytes its structures hold (`info memory`): the cluster pairs and sort, the index list
  // where a fix reads it, the last rebuild's permutation.
  size_t memoryBytes() const {
    return ranges_.memoryBytes() + list_.memoryBytes() + capacityBytes(lastPermutation_);
  }

 private:
  bool due(const System& system, double largestMove2) const;

  NeighborList list_;
  NeighborRanges ranges_;
  bool needList_ = false, neighborsReplayed_ = false;
  bool ghostsForFixes_ = false;
  std::vector<std::uint32_t> lastPermutation_;
  double support_ = 0.0, skin_ = 0.0;
  std::int64_t builds_ = 0;
  std::optional<BalanceSchedule> balance_;
  std::int64_t nextBalance_ = 0;  // the first step at which a rebuild rebalances
  bool replaying_ = false;        // start() rebuilds the last run's structures
};

}  // namespace sph
