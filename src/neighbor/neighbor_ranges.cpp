#include "neighbor/neighbor_ranges.h"

#include <algorithm>
#include <cmath>

namespace sph {

Vec3 NeighborRanges::cellSize(int dimension, double cutoff) {
  return Vec3(0.125 * cutoff, cutoff, dimension == 3 ? cutoff : 1.0);
}

void NeighborRanges::build(const Particles& P, int dimension, double cutoff) {
  cutoff_ = cutoff;
  runsPerParticle_ = dimension == 3 ? 9 : 3;
  grid_.build(P.x, P.size(), dimension, cellSize(dimension, cutoff));
  const std::vector<std::uint32_t>& order = grid_.order();
  sortedIndex_.resize(order.size());
  identity_ = true;
  for (size_t k = 0; k < order.size(); ++k) {
    sortedIndex_[order[k]] = static_cast<std::uint32_t>(k);
    identity_ = identity_ && order[k] == k;
  }
  const auto& dims = grid_.dims();
  const auto& start = grid_.start();
  const size_t columns = static_cast<size_t>(dims[1]) * dims[2];
  columnStart_.resize(columns + 1);
  const int colours = dimension == 3 ? 6 : 2;
  byColour_.assign(colours, {});
  for (size_t c = 0; c <= columns; ++c) columnStart_[c] = start[c * dims[0]];
  for (size_t c = 0; c < columns; ++c) {
    if (columnStart_[c + 1] == columnStart_[c]) continue;
    const int y = static_cast<int>(c % dims[1]), z = static_cast<int>(c / dims[1]);
    const int colour = dimension == 3 ? y % 3 + 3 * (z % 2) : y % 2;
    byColour_[colour].push_back(static_cast<std::uint32_t>(c));
  }
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  runs_.assign(static_cast<size_t>(n) * runsPerParticle_, Run{0, 0});
  const double cut2 = cutoff * cutoff;
  const int zlo = dimension == 3 ? -1 : 0, zhi = dimension == 3 ? 1 : 0;
  // The distance from coordinate v to cell column c in direction d (0 inside).
  const auto gap = [&](double v, int c, int d) {
    const double lo = grid_.cellLo(c, d), hi = lo + grid_.cellWidth(d);
    return v < lo ? lo - v : (v > hi ? v - hi : 0.0);
  };
  std::uint64_t candidates = 0;
#pragma omp parallel for schedule(static) reduction(+ : candidates)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& xi = P.x[static_cast<size_t>(i)];
    const int cy = grid_.cellOf(xi[1], 1), cz = grid_.cellOf(xi[2], 2);
    Run* run = runs_.data() + static_cast<size_t>(i) * runsPerParticle_;
    for (int dz = zlo; dz <= zhi; ++dz) {
      for (int dy = -1; dy <= 1; ++dy, ++run) {
        const int y = cy + dy, z = cz + dz;
        if (y < 0 || y >= dims[1] || z < 0 || z >= dims[2]) continue;
        const double gy = gap(xi[1], y, 1), gz = dimension == 3 ? gap(xi[2], z, 2) : 0.0;
        const double w2 = cut2 - gy * gy - gz * gz;
        if (w2 < 0.0) continue;
        const double w = std::sqrt(w2);
        const int b0 = grid_.cellOf(xi[0] - w, 0), b1 = grid_.cellOf(xi[0] + w, 0);
        const std::uint32_t first = start[grid_.index(b0, y, z)];
        const std::uint32_t last = start[grid_.index(b1, y, z) + 1];
        *run = Run{first, last - first};
        candidates += last - first;
      }
    }
  }
  candidates_ = candidates;
}

}  // namespace sph
