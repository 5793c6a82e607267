#include "neighbor/neighbor_ranges.h"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
// The mean particle volume m/rho of the owned particles, summed in order (the cell sizes it
// gives must not depend on the thread count); 0 where it is not positive and finite.
double meanVolume(const Particles& P) {
  double sum = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) sum += P.mass[i] / P.rho[i];
  const double mean = P.owned() > 0 ? sum / static_cast<double>(P.owned()) : 0.0;
  return std::isfinite(mean) && mean > 0.0 ? mean : 0.0;
}
}  // namespace

Vec3 NeighborRanges::cellSize(const Particles& P, int dimension, double cutoff) {
  // A cluster is compact in every direction when its column is about as wide as
  // kClusterSize particles in a square (a cube) are: sqrt(8) spacings in 2D, 2 in 3D. The
  // cutoff over a multiple of 1/4 keeps the rounding of the mean from moving the width.
  double split = 1.0;
  if (const double volume = meanVolume(P); volume > 0.0) {
    const double width =
        std::pow(static_cast<double>(ClusterPairs::kClusterSize) * volume, 1.0 / dimension);
    split = std::clamp(std::round(4.0 * cutoff / width) / 4.0, 1.0, 4.0);
  }
  const double across = cutoff / split;
  return Vec3(0.125 * cutoff, across, dimension == 3 ? across : 1.0);
}

void NeighborRanges::build(const Particles& P, int dimension, double cutoff) {
  cutoff_ = cutoff;
  grid_.build(P.x, P.size(), dimension, cellSize(P, dimension, cutoff));
  const std::vector<std::uint32_t>& order = grid_.order();
  identity_ = true;
  for (size_t k = 0; k < order.size() && identity_; ++k) identity_ = order[k] == k;
  clusters_.build(P, grid_, dimension, cutoff);
}

}  // namespace sph
