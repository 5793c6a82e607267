#include "domain/create_atoms.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/interrupt.h"

namespace sph {

namespace {
// The part of the box the region can reach: its bounds clipped to the box.
void searchBounds(const Region* region, const Box& box, Vec3& lo, Vec3& hi) {
  lo = box.lo, hi = box.hi;
  if (!region) return;
  Vec3 rlo, rhi;
  region->bounds(rlo, rhi);
  lo = lo.cwiseMax(rlo), hi = hi.cwiseMin(rhi);
}

bool accepted(const Vec3& x, const Region* region, const Box& box, int dimension) {
  return box.inside(x, dimension) && (!region || region->contains(x));
}
}  // namespace

double latticeCandidates(const Lattice& lattice, const Region* region, const Box& box,
                         int dimension) {
  Vec3 lo, hi;
  searchBounds(region, box, lo, hi);
  const Vec3 cell = lattice.cellSize();
  double n = static_cast<double>(lattice.basis().size());
  for (int d = 0; d < dimension; ++d) {
    if (!(lo[d] <= hi[d])) return 0.0;
    n *= std::floor((hi[d] - lo[d]) / cell[d]) + 5.0;
  }
  return n;
}

namespace {
// Calls visit(x) for every lattice point inside the region and the box, in LAMMPS's order.
// Cell index ranges along each axis are widened by two cells so that basis points with
// fractions up to 2 (basis + origin) near the bounds are not missed.
template <typename Visit>
void forEachLatticePoint(const Lattice& lattice, const Region* region, const Box& box,
                         int dimension, Visit&& visit) {
  Vec3 lo, hi;
  searchBounds(region, box, lo, hi);
  for (int d = 0; d < dimension; ++d) {
    if (!(lo[d] <= hi[d])) return;
  }
  const Vec3 cell = lattice.cellSize();
  const std::vector<Vec3> basis = lattice.basis();
  std::int64_t first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
  for (int d = 0; d < dimension; ++d) {
    first[d] = static_cast<std::int64_t>(std::floor(lo[d] / cell[d])) - 2;
    last[d] = static_cast<std::int64_t>(std::ceil(hi[d] / cell[d])) + 1;
  }
  for (std::int64_t k = first[2]; k <= last[2]; ++k) {
    for (std::int64_t j = first[1]; j <= last[1]; ++j) {
      stopIfInterrupted();  // once per row of cells
      for (std::int64_t i = first[0]; i <= last[0]; ++i) {
        for (const Vec3& b : basis) {
          Vec3 x((static_cast<double>(i) + b.x()) * cell.x(),
                 (static_cast<double>(j) + b.y()) * cell.y(),
                 (static_cast<double>(k) + b.z()) * cell.z());
          if (dimension == 2) x.z() = 0.0;
          if (accepted(x, region, box, dimension)) visit(x);
        }
      }
    }
  }
}
}  // namespace

std::vector<Vec3> latticePoints(const Lattice& lattice, const Region* region, const Box& box,
                                int dimension) {
  std::vector<Vec3> points;
  forEachLatticePoint(lattice, region, box, dimension,
                      [&points](const Vec3& x) { points.push_back(x); });
  return points;
}

std::size_t latticePointCount(const Lattice& lattice, const Region* region, const Box& box,
                              int dimension) {
  std::size_t n = 0;
  forEachLatticePoint(lattice, region, box, dimension, [&n](const Vec3&) { ++n; });
  return n;
}

std::optional<Vec3> singlePoint(const Vec3& x, const Box& box, int dimension) {
  if (dimension == 2 && x.z() != 0.0) return std::nullopt;
  if (!box.inside(x, dimension)) return std::nullopt;
  return x;
}

std::vector<Vec3> randomPoints(std::size_t n, std::uint64_t seed, const Region* region,
                               const Box& box, int dimension) {
  std::vector<Vec3> points;
  Vec3 lo, hi;
  searchBounds(region, box, lo, hi);
  for (int d = 0; d < dimension; ++d) {
    if (!(lo[d] < hi[d])) return points;
  }
  std::mt19937_64 generator(seed);
  const auto uniform = [&generator] {
    return static_cast<double>(generator() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
  };
  points.reserve(n);
  const std::size_t maxTries = 1000 * n + 10000;
  for (std::size_t tries = 0; points.size() < n && tries < maxTries; ++tries) {
    if (tries % 65536 == 0) stopIfInterrupted();
    Vec3 x = Vec3::Zero();
    for (int d = 0; d < dimension; ++d) x[d] = lo[d] + uniform() * (hi[d] - lo[d]);
    if (accepted(x, region, box, dimension)) points.push_back(x);
  }
  return points;
}

}  // namespace sph
