#include "neighbor/cell_grid.h"

#include <algorithm>
#include <cmath>

namespace sph {

void CellGrid::build(const VectorField& x, size_t n, int dimension, const Vec3& cellSize) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (n > 0) lo = hi = x[0];
  for (size_t i = 1; i < n; ++i) lo = lo.cwiseMin(x[i]), hi = hi.cwiseMax(x[i]);
  Vec3 cell = cellSize;
  const auto countCells = [&](const Vec3& c) {
    double total = 1.0;
    for (int d = 0; d < dimension; ++d) total *= std::floor((hi[d] - lo[d]) / c[d]) + 1.0;
    return total;
  };
  // At most ~4 cells per point (plus a floor for tiny systems): widen the narrowest cells
  // first, so that the stripes of NeighborRanges keep their height and only their bins widen.
  while (countCells(cell) > 4.0 * static_cast<double>(n) + 64.0) {
    int narrowest = 0;
    for (int d = 1; d < dimension; ++d) narrowest = cell[d] < cell[narrowest] ? d : narrowest;
    cell[narrowest] *= 2.0;
  }
  lo_ = lo;
  invCell_ = cell.cwiseInverse();
  dims_ = {1, 1, 1};
  for (int d = 0; d < dimension; ++d) {
    dims_[d] = static_cast<int>(std::floor((hi[d] - lo[d]) * invCell_[d])) + 1;
  }
  const size_t cells = static_cast<size_t>(dims_[0]) * dims_[1] * dims_[2];
  std::vector<std::uint32_t> cellIndex(n);  // per point, only while sorting
  start_.assign(cells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const auto c = cellOf(x[i]);
    cellIndex[i] = static_cast<std::uint32_t>(index(c[0], c[1], c[2]));
    ++start_[cellIndex[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < n; ++i) order_[fill[cellIndex[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::cellOf(const Vec3& p) const {
  return {cellOf(p[0], 0), cellOf(p[1], 1), cellOf(p[2], 2)};
}

int CellGrid::cellOf(double value, int d) const {
  if (dims_[d] == 1) return 0;
  // Clamp in floating point first: a far value must not overflow the int conversion.
  const double c = std::clamp((value - lo_[d]) * invCell_[d], 0.0, dims_[d] - 1.0);
  return static_cast<int>(c);
}

}  // namespace sph
