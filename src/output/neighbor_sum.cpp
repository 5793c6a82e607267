#include "output/neighbor_sum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sph/kernels.h"

namespace sph {

namespace {
// A uniform grid of cells over the particles, in `dim` directions.
struct CellGrid {
  int dim = 3;
  std::array<bool, 3> periodic{};
  std::array<double, 3> origin{}, size{}, length{};  // length: the box length if periodic
  std::array<long, 3> count{1, 1, 1};
  std::vector<size_t> start;   // cell c holds sorted[start[c] .. start[c + 1])
  std::vector<size_t> sorted;  // particle indices ordered by cell
  std::vector<size_t> cellOf;  // per particle

  long coordinate(int d, double x) const {
    auto c = static_cast<long>(std::floor((x - origin[d]) / size[d]));
    if (periodic[d]) {
      c %= count[d];
      if (c < 0) c += count[d];
    }
    return std::clamp(c, 0L, count[d] - 1);
  }
  size_t index(const std::array<long, 3>& c) const {
    return static_cast<size_t>((c[2] * count[1] + c[1]) * count[0] + c[0]);
  }
};

CellGrid buildGrid(const Particles& P, const Box& box, int dim, double support) {
  CellGrid g;
  g.dim = dim;
  const size_t n = P.owned();
  for (int d = 0; d < dim; ++d) {
    g.periodic[d] = box.defined && box.periodic(d);
    if (g.periodic[d]) {
      g.origin[d] = box.lo[d];
      g.length[d] = box.hi[d] - box.lo[d];
      g.count[d] = std::max(1L, static_cast<long>(std::floor(g.length[d] / support)));
      g.size[d] = g.length[d] / static_cast<double>(g.count[d]);
    } else {
      double lo = 0.0, hi = 0.0;
      if (n > 0) {
        lo = hi = P.x[0][d];
        for (size_t i = 1; i < n; ++i) lo = std::min(lo, P.x[i][d]), hi = std::max(hi, P.x[i][d]);
      }
      g.origin[d] = lo;
      g.size[d] = support;
      g.count[d] = static_cast<long>(std::floor((hi - lo) / support)) + 1;
    }
  }
  // Keep the grid no larger than a few cells per particle: coarser cells are still correct.
  const auto cells = [&] { return g.count[0] * g.count[1] * g.count[2]; };
  const long limit = 8 * static_cast<long>(n) + 64;
  while (cells() > limit) {
    for (int d = 0; d < dim; ++d) {
      if (g.count[d] <= 1) continue;
      g.count[d] = (g.count[d] + 1) / 2;
      g.size[d] = g.periodic[d] ? g.length[d] / static_cast<double>(g.count[d]) : g.size[d] * 2.0;
    }
  }
  g.cellOf.resize(n);
  g.start.assign(static_cast<size_t>(cells()) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    std::array<long, 3> c{0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = g.coordinate(d, P.x[i][d]);
    g.cellOf[i] = g.index(c);
    ++g.start[g.cellOf[i] + 1];
  }
  for (size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  g.sorted.resize(n);
  std::vector<size_t> fill(g.start.begin(), g.start.end() - 1);
  for (size_t i = 0; i < n; ++i) g.sorted[fill[g.cellOf[i]]++] = i;
  return g;
}

// The distinct cells next to (and including) cell `c`, wrapping in periodic directions.
std::vector<size_t> neighbourCells(const CellGrid& g, const std::array<long, 3>& c) {
  std::vector<size_t> out;
  std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int d = 0; d < g.dim; ++d) lo[d] = -1, hi[d] = 1;
  for (long dz = lo[2]; dz <= hi[2]; ++dz) {
    for (long dy = lo[1]; dy <= hi[1]; ++dy) {
      for (long dx = lo[0]; dx <= hi[0]; ++dx) {
        std::array<long, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
        bool inside = true;
        for (int d = 0; d < g.dim; ++d) {
          if (g.periodic[d]) {
            n[d] = (n[d] % g.count[d] + g.count[d]) % g.count[d];
          } else if (n[d] < 0 || n[d] >= g.count[d]) {
            inside = false;
          }
        }
        if (inside) out.push_back(g.index(n));
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}
}  // namespace

std::vector<double> neighborKernelSum(const Particles& particles, const Box& box, int dimension,
                                      KernelKind kernel, double h,
                                      const std::vector<double>& weight) {
  const size_t n = particles.owned();
  if (weight.size() != n) throw std::logic_error("neighborKernelSum: one weight per particle");
  std::vector<double> sum(n, 0.0);
  if (n == 0) return sum;
  const int dim = dimension == 2 ? 2 : 3;
  if (dim > particles.dimension()) throw std::logic_error("neighborKernelSum: a 2D store for 3D");
  withKernel(kernel, dim, h, [&](const auto& W) {
    const double support = W.support();
    const CellGrid g = buildGrid(particles, box, dim, support);
    const auto x = particles.x.pointers();
    const auto cells = static_cast<long>(g.start.size() - 1);
#pragma omp parallel for schedule(dynamic, 64)
    for (long cell = 0; cell < cells; ++cell) {
      const auto first = g.start[static_cast<size_t>(cell)];
      const auto last = g.start[static_cast<size_t>(cell) + 1];
      if (first == last) continue;
      const std::array<long, 3> c{cell % g.count[0], (cell / g.count[0]) % g.count[1],
                                  cell / (g.count[0] * g.count[1])};
      const std::vector<size_t> near = neighbourCells(g, c);
      for (size_t ka = first; ka < last; ++ka) {
        const size_t a = g.sorted[ka];
        double s = 0.0;
        for (size_t other : near) {
          for (size_t k = g.start[other]; k < g.start[other + 1]; ++k) {
            const size_t b = g.sorted[k];
            double r2 = 0.0;
            for (int d = 0; d < dim; ++d) {
              double dx = x[d][a] - x[d][b];
              if (g.periodic[d]) dx -= g.length[d] * std::round(dx / g.length[d]);
              r2 += dx * dx;
            }
            if (r2 < support * support) s += weight[b] * W.W(std::sqrt(r2));
          }
        }
        sum[a] = s;
      }
    }
  });
  return sum;
}

}  // namespace sph
