#pragma once
#include <array>
#include <vector>

#include "domain/box.h"

namespace sph {

// The processor grid the `processors` command asks for: 0 in a direction lets sph choose.
struct ProcessorRequest {
  std::array<int, 3> grid{0, 0, 0};
};

// The box cut into a grid of subdomains, one per rank, as LAMMPS's `processors` and
// `balance` do: in each direction d the cuts cuts[d][0] = 0 < ... < cuts[d][grid[d]] = 1 are
// fractions of the box length, even by default (balance moves them). Rank r sits at grid
// coordinates (r % gx, (r / gx) % gy, r / (gx gy)) and owns the particles whose coordinates lie
// in [lo, hi) of its subdomain; every rank knows the whole grid.
class Decomposition {
 public:
  // A grid of `ranks` subdomains for this box: `request`'s where it fixes a direction, and
  // otherwise the factorisation with the least subdomain surface (the halo the ranks
  // exchange), as LAMMPS chooses. In 2D the grid is one deep in z. Throws InputError
  // ("processors: ...") where the request cannot make `ranks`.
  static std::array<int, 3> chooseGrid(const ProcessorRequest& request, const Vec3& length,
                                       int dimension, int ranks);

  // Even cuts of a `grid` for the rank `rank`.
  void setup(const std::array<int, 3>& grid, int rank);
  // New cuts in direction d (balance): grid[d] + 1 increasing fractions from 0 to 1.
  void setCuts(int d, std::vector<double> cuts);

  const std::array<int, 3>& grid() const { return grid_; }
  const std::array<int, 3>& coords() const { return coords_; }
  const std::vector<double>& cuts(int d) const { return cuts_[static_cast<size_t>(d)]; }
  int rank() const { return rankAt(coords_); }
  int rankAt(const std::array<int, 3>& coords) const {
    return coords[0] + grid_[0] * (coords[1] + grid_[1] * coords[2]);
  }
  // The rank whose subdomain holds x (positions outside the box go to the nearest subdomain).
  int rankOf(const Vec3& x, const Box& box) const;
  // This rank's subdomain.
  double lo(const Box& box, int d) const { return boundary(box, d, coords_[d]); }
  double hi(const Box& box, int d) const { return boundary(box, d, coords_[d] + 1); }
  // The smallest subdomain width in direction d over all ranks.
  double narrowest(const Box& box, int d) const;
  // The neighbouring rank in direction d, step -1 or +1; -1 across a non-periodic face.
  int neighbor(const Box& box, int d, int step) const;
  // Whether going one step (-1 or +1) from this rank in d crosses the periodic face.
  bool wraps(int d, int step) const {
    return step < 0 ? coords_[d] == 0 : coords_[d] == grid_[d] - 1;
  }

 private:
  double boundary(const Box& box, int d, int cut) const;

  std::array<int, 3> grid_{1, 1, 1}, coords_{0, 0, 0};
  std::array<std::vector<double>, 3> cuts_{
      std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0}};
};

}  // namespace sph
