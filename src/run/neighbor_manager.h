#pragma once
#include <cstdint>
#include <vector>

#include "app/system.h"
#include "neighbor/neighbor_list.h"

namespace sph {

// Owns the neighbour list of a run and decides when to rebuild it (neigh_modify every N
// delay M check yes|no: with check, only when some particle has moved more than half the
// skin since the last build). A rebuild wraps periodic coordinates, shrink-wraps `s`
// boundaries, reorders the owned particles by cell for memory locality, makes the periodic
// ghosts and builds the list at cutoff 2h + skin.
class NeighborManager {
 public:
  void configure(double support, double skin) { support_ = support, skin_ = skin; }
  void rebuild(System& system);
  // Rebuilds when due, otherwise refreshes the ghosts; returns true on a rebuild.
  bool update(System& system, bool force);
  const NeighborList& list() const { return list_; }
  std::int64_t builds() const { return builds_; }
  double skin() const { return skin_; }

 private:
  bool due(const System& system) const;

  NeighborList list_;
  std::vector<Vec3> positionsAtBuild_;
  double support_ = 0.0, skin_ = 0.0;
  std::int64_t stepOfBuild_ = 0, builds_ = 0;
};

}  // namespace sph
