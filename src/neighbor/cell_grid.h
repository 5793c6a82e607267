#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/capacity_bytes.h"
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
    return static_cast<std::int64_t>(column(cy, cz)) * dims_[0] + cx;
  }
  const std::array<int, 3>& dims() const { return dims_; }
  // The columns (the runs of cells along x) are numbered 0 .. dims[1] dims[2] - 1 in the
  // order the sort keeps them: in 2D by y; in 3D along a Hilbert curve over (y, z), so that any
  // run of consecutive columns (a chunk of ClusterPairs) is a compact bundle rather than a thin
  // slab, and few of its pairs cross to another run.
  std::uint32_t column(int cy, int cz) const {
    return columnRank_[static_cast<size_t>(cz) * dims_[1] + cy];
  }
  // The cell (y, z) of column k.
  std::array<int, 2> columnCell(std::uint32_t k) const {
    const std::uint32_t at = columnAt_[k];
    return {static_cast<int>(at % dims_[1]), static_cast<int>(at / dims_[1])};
  }
  // The lower face of cell column c in direction d, and the cells' width there.
  double cellLo(int c, int d) const { return lo_[d] + c / invCell_[d]; }
  double cellWidth(int d) const { return 1.0 / invCell_[d]; }
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<std::uint32_t>& order() const { return order_; }

  // The bytes it holds (`info memory`).
  size_t memoryBytes() const {
    return capacityBytes(start_) + capacityBytes(order_) + capacityBytes(columnRank_) +
           capacityBytes(columnAt_);
  }

 private:
  void numberColumns(int dimension);

  Vec3 lo_ = Vec3::Zero();
  Vec3 invCell_ = Vec3::Ones();
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_, order_;
  // columnRank_[z dims[1] + y]: the column's number; columnAt_ the inverse.
  std::vector<std::uint32_t> columnRank_{0}, columnAt_{0};
};

}  // namespace sph
