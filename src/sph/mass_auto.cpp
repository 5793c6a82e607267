#include "sph/mass_auto.h"

#include <cmath>
#include <cstdint>

#include "sph/kernels.h"

namespace sph {

namespace {
// How many cells the sum visits along each axis on either side of the centre.
std::int64_t reachAlong(const Vec3& cell, int d, double h) {
  return static_cast<std::int64_t>(std::ceil(2.0 * h / cell[d])) + 2;
}
}  // namespace

double latticeKernelSumPoints(const Lattice& lattice, int dim, double h) {
  double n = static_cast<double>(lattice.basis().size());
  for (int d = 0; d < dim; ++d) {
    n *= 2.0 * std::ceil(2.0 * h / lattice.cellSize()[d]) + 5.0;
  }
  return n;
}

// Visits every cell within the support (plus two cells for basis offsets) around the cell of
// basis point 0 and adds W for each lattice point nearer than 2h.
double latticeKernelSum(const Lattice& lattice, KernelKind kernel, int dim, double h) {
  const Vec3 cell = lattice.cellSize();
  const std::vector<Vec3> basis = lattice.basis();
  const Vec3 x0 = basis.front().cwiseProduct(cell);
  const double support = 2.0 * h;
  std::int64_t reach[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) reach[d] = reachAlong(cell, d, h);
  return withKernel(kernel, dim, h, [&](const auto& W) {
    double sum = 0.0;
    for (std::int64_t k = -reach[2]; k <= reach[2]; ++k) {
      for (std::int64_t j = -reach[1]; j <= reach[1]; ++j) {
        for (std::int64_t i = -reach[0]; i <= reach[0]; ++i) {
          for (const Vec3& b : basis) {
            Vec3 x((static_cast<double>(i) + b.x()) * cell.x(),
                   (static_cast<double>(j) + b.y()) * cell.y(),
                   (static_cast<double>(k) + b.z()) * cell.z());
            if (dim == 2) x.z() = x0.z();
            const double r = (x - x0).norm();
            if (r < support) sum += W.W(r);
          }
        }
      }
    }
    return sum;
  });
}

double massForDensity(const Lattice& lattice, KernelKind kernel, int dim, double h, double rho0) {
  return rho0 / latticeKernelSum(lattice, kernel, dim, h);
}

}  // namespace sph
