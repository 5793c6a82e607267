#pragma once
#include <cstdint>
#include <vector>

#include "core/capacity_bytes.h"
#include "neighbor/cell_grid.h"
#include "particles/particles.h"

namespace sph {

// A full Verlet list: for every owned particle, every other particle (owned or ghost) closer
// than the list cutoff (kernel support + skin), in compressed rows. Full rather than half
// lists: each pair is visited from both sides, so the force loop writes only its own
// particle and OpenMP threads never race, and results do not depend on the thread count.
class NeighborList {
 public:
  // `interacts` (may be empty: all pairs) filters by type pair, index I*(ntypes+1)+J.
  void build(const Particles& particles, int dimension, double cutoff,
             const std::vector<bool>& interacts, int ntypes);

  const std::uint32_t* begin(size_t i) const { return neighbors_.data() + offsets_[i]; }
  const std::uint32_t* end(size_t i) const { return neighbors_.data() + offsets_[i + 1]; }
  size_t pairs() const { return neighbors_.size(); }
  double cutoff() const { return cutoff_; }

  // The bytes it holds (`info memory`).
  size_t memoryBytes() const { return capacityBytes(offsets_) + capacityBytes(neighbors_); }

 private:
  std::vector<std::uint64_t> offsets_;
  std::vector<std::uint32_t> neighbors_;
  CellGrid grid_;
  double cutoff_ = 0.0;
};

}  // namespace sph
