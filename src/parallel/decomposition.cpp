#include "parallel/decomposition.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/error.h"

namespace sph {

std::array<int, 3> Decomposition::chooseGrid(const ProcessorRequest& request, const Vec3& length,
                                             int dimension, int ranks) {
  if (dimension == 2 && request.grid[2] > 1) {
    throw InputError(
        fmt::format("processors: a 2d scene is one subdomain deep in z, not {}", request.grid[2]),
        3);
  }
  std::array<int, 3> best{0, 0, 0};
  double bestSurface = std::numeric_limits<double>::infinity();
  const int zMax = dimension == 2 ? 1 : ranks;
  for (int px = 1; px <= ranks; ++px) {
    if (ranks % px != 0 || (request.grid[0] && request.grid[0] != px)) continue;
    for (int py = 1; py <= ranks / px; ++py) {
      if ((ranks / px) % py != 0 || (request.grid[1] && request.grid[1] != py)) continue;
      const int pz = ranks / px / py;
      if (pz > zMax || (request.grid[2] && request.grid[2] != pz)) continue;
      // The faces of one subdomain (in 2D its edges): the halo it exchanges is proportional.
      const double ax = length[0] / px, ay = length[1] / py, az = length[2] / pz;
      const double surface = dimension == 2 ? ax + ay : ax * ay + ay * az + ax * az;
      if (surface < bestSurface * (1.0 - 1e-12)) bestSurface = surface, best = {px, py, pz};
    }
  }
  if (best[0] == 0) {
    throw InputError(fmt::format("processors: a {} x {} x {} grid cannot hold {} ranks",
                                 request.grid[0] ? std::to_string(request.grid[0]) : "*",
                                 request.grid[1] ? std::to_string(request.grid[1]) : "*",
                                 request.grid[2] ? std::to_string(request.grid[2]) : "*", ranks),
                     0);
  }
  return best;
}

void Decomposition::setup(const std::array<int, 3>& grid, int rank) {
  grid_ = grid;
  coords_ = {rank % grid[0], (rank / grid[0]) % grid[1], rank / (grid[0] * grid[1])};
  for (int d = 0; d < 3; ++d) {
    std::vector<double>& c = cuts_[static_cast<size_t>(d)];
    c.resize(static_cast<size_t>(grid[d]) + 1);
    for (int k = 0; k <= grid[d]; ++k) c[static_cast<size_t>(k)] = static_cast<double>(k) / grid[d];
  }
}

void Decomposition::setCuts(int d, std::vector<double> cuts) {
  if (cuts.size() != static_cast<size_t>(grid_[d]) + 1 || cuts.front() != 0.0 ||
      cuts.back() != 1.0 || !std::is_sorted(cuts.begin(), cuts.end())) {
    throw std::logic_error("Decomposition::setCuts: not grid + 1 increasing fractions of 0..1");
  }
  cuts_[static_cast<size_t>(d)] = std::move(cuts);
}

double Decomposition::boundary(const Box& box, int d, int cut) const {
  // The outer faces are the box's own, exactly, so no particle inside the box falls outside.
  if (cut == 0) return box.lo[d];
  if (cut == grid_[d]) return box.hi[d];
  return box.lo[d] + cuts_[static_cast<size_t>(d)][static_cast<size_t>(cut)] * box.length()[d];
}

int Decomposition::rankOf(const Vec3& x, const Box& box) const {
  std::array<int, 3> c{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    int k = 0;
    while (k + 1 < grid_[d] && x[d] >= boundary(box, d, k + 1)) ++k;
    c[static_cast<size_t>(d)] = k;
  }
  return rankAt(c);
}

double Decomposition::narrowest(const Box& box, int d) const {
  double width = std::numeric_limits<double>::infinity();
  for (int k = 0; k < grid_[d]; ++k)
    width = std::min(width, boundary(box, d, k + 1) - boundary(box, d, k));
  return width;
}

int Decomposition::neighbor(const Box& box, int d, int step) const {
  std::array<int, 3> c = coords_;
  c[static_cast<size_t>(d)] += step;
  if (c[d] < 0 || c[d] >= grid_[d]) {
    if (!box.periodic(d)) return -1;
    c[static_cast<size_t>(d)] = (c[d] + grid_[d]) % grid_[d];
  }
  return rankAt(c);
}

}  // namespace sph
