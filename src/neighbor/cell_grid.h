#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "particles/particles.h"

namespace sph {

// A uniform grid of cells at least `cellSize` wide over the bounding box of some points,
// with the points sorted by cell (counting sort): the points of cell c are
// order[start[c]] .. order[start[c+1]-1].
class CellGrid {
 public:
  // Bins points [0, n) of x. The grid is coarsened if it would have far more cells than
  // points (a particle far away must not exhaust memory).
  void build(const VectorField& x, size_t n, int dimension, double cellSize) {
    build(x, n, dimension, Vec3::Constant(cellSize));
  }
  // Cells `cellSize[d]` wide in direction d.
  void build(const VectorField& x, size_t n, int dimension, const Vec3& cellSize);

  std::array<int, 3> cellOf(const Vec3& p) const;
  // The cell column of coordinate `value` in direction d, clamped to the grid.
  int cellOf(double value, int d) const;
  std::int64_t index(int cx, int cy, int cz) const {
    return (static_cast<std::int64_t>(cz) * dims_[1] + cy) * dims_[0] + cx;
  }
  const std::array<int, 3>& dims() const { return dims_; }
  // The lower face of cell column c in direction d, and the cells' width there.
  double cellLo(int c, int d) const { return lo_[d] + c / invCell_[d]; }
  double cellWidth(int d) const { return 1.0 / invCell_[d]; }
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<std::uint32_t>& order() const { return order_; }

 private:
  Vec3 lo_ = Vec3::Zero();
  Vec3 invCell_ = Vec3::Ones();
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_, order_;
};

}  // namespace sph
