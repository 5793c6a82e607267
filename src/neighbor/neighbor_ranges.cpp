#include "neighbor/neighbor_ranges.h"

namespace sph {

Vec3 NeighborRanges::cellSize(int dimension, double cutoff) {
  return Vec3(0.125 * cutoff, cutoff, dimension == 3 ? cutoff : 1.0);
}

void NeighborRanges::build(const Particles& P, int dimension, double cutoff) {
  cutoff_ = cutoff;
  grid_.build(P.x, P.size(), dimension, cellSize(dimension, cutoff));
  const std::vector<std::uint32_t>& order = grid_.order();
  identity_ = true;
  for (size_t k = 0; k < order.size() && identity_; ++k) identity_ = order[k] == k;
  clusters_.build(P, grid_, dimension, cutoff);
}

}  // namespace sph
