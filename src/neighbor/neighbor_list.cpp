#include "neighbor/neighbor_list.h"

namespace sph {

namespace {
// Calls visit(j) for every particle j != i within the cutoff of owned particle i.
template <typename Visit>
void forNeighbors(const CellGrid& grid, const Particles& P, int dimension, size_t i, double cut2,
                  Visit&& visit) {
  const auto c = grid.cellOf(P.x[i]);
  const auto& dims = grid.dims();
  const int zlo = dimension == 3 ? -1 : 0, zhi = dimension == 3 ? 1 : 0;
  for (int dz = zlo; dz <= zhi; ++dz) {
    const int cz = c[2] + dz;
    if (cz < 0 || cz >= dims[2]) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      const int cy = c[1] + dy;
      if (cy < 0 || cy >= dims[1]) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = c[0] + dx;
        if (cx < 0 || cx >= dims[0]) continue;
        const auto cell = grid.index(cx, cy, cz);
        for (auto k = grid.start()[cell]; k < grid.start()[cell + 1]; ++k) {
          const std::uint32_t j = grid.order()[k];
          if (j == i) continue;
          if ((P.x[i] - P.x[j]).squaredNorm() < cut2) visit(j);
        }
      }
    }
  }
}
}  // namespace

void NeighborList::build(const Particles& P, int dimension, double cutoff,
                         const std::vector<bool>& interacts, int ntypes) {
  cutoff_ = cutoff;
  grid_.build(P.x, P.size(), dimension, cutoff);
  const size_t n = P.owned();
  const double cut2 = cutoff * cutoff;
  const auto accepted = [&](size_t i, std::uint32_t j) {
    return interacts.empty() ||
           interacts[static_cast<size_t>(P.type[i] * (ntypes + 1) + P.type[j])];
  };
  offsets_.assign(n + 1, 0);
  // Two passes (count, then fill) keep the list in a fixed order for any thread count.
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    std::uint64_t count = 0;
    forNeighbors(grid_, P, dimension, i, cut2, [&](std::uint32_t j) { count += accepted(i, j); });
    offsets_[i + 1] = count;
  }
  for (size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbors_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; ++i) {
    std::uint64_t k = offsets_[i];
    forNeighbors(grid_, P, dimension, i, cut2, [&](std::uint32_t j) {
      if (accepted(i, j)) neighbors_[k++] = j;
    });
  }
}

}  // namespace sph
