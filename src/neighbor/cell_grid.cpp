#include "neighbor/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sph {

namespace {
// The position of cell (x, y) along the Hilbert curve through a square of side 2^order (the
// classic construction: one quadrant per bit from the top, each rotated and flipped so that
// the curve stays continuous).
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y, int order) {
  const std::uint32_t n = 1u << order;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = n - 1 - x, y = n - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}
}  // namespace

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
  numberColumns(dimension);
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

void CellGrid::numberColumns(int dimension) {
  const size_t columns = static_cast<size_t>(dims_[1]) * dims_[2];
  columnAt_.resize(columns);
  for (size_t k = 0; k < columns; ++k) columnAt_[k] = static_cast<std::uint32_t>(k);
  if (dimension == 3 && dims_[2] > 1) {
    int order = 1;
    while ((1 << order) < std::max(dims_[1], dims_[2])) ++order;
    std::vector<std::uint64_t> key(columns);
    for (size_t k = 0; k < columns; ++k) {
      key[k] = hilbertIndex(static_cast<std::uint32_t>(k % dims_[1]),
                            static_cast<std::uint32_t>(k / dims_[1]), order);
    }
    std::sort(columnAt_.begin(), columnAt_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  }
  columnRank_.resize(columns);
  for (size_t k = 0; k < columns; ++k) columnRank_[columnAt_[k]] = static_cast<std::uint32_t>(k);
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
