#include "output/compute_sph_probe.h"

#include <fmt/format.h>

#include <cmath>

#include "core/communicator.h"
#include "core/error.h"
#include "sph/kernels.h"
#include "state/system.h"

namespace sph {

std::string ComputeSphProbe::describe() const {
  return fmt::format("sph/probe: {} at ({:g}, {:g}, {:g}) from group {}", params_.field->name,
                     params_.point.x(), params_.point.y(), params_.point.z(), group());
}

double ComputeSphProbe::scalar(const System& system) const {
  if (!system.pair) {
    throw RunError(
        fmt::format("compute {}: sph/probe needs a pair_style sph (for the kernel and H)", id()));
  }
  const Particles& P = system.particles;
  const double h = system.pair->h, support = 2.0 * h;
  const int dim = system.dimension;
  const Box& box = system.box;
  // One pass over the owned particles: a probe is read at thermo or output steps only.
  return withKernel(system.pair->kernel, dim, h, [&](const auto& kernel) {
    double weighted = 0.0, sum = 0.0;
    for (size_t b = 0; b < P.owned(); ++b) {
      if (!(P.groupMask[b] & groupBit()) || !(P.rho[b] > 0.0)) continue;
      double r2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        double dx = params_.point[d] - P.x[b][d];
        if (box.defined && box.periodic(d)) {
          const double L = box.hi[d] - box.lo[d];
          dx -= L * std::round(dx / L);
        }
        r2 += dx * dx;
      }
      if (r2 >= support * support) continue;
      const double w = P.mass[b] / P.rho[b] * kernel.W(std::sqrt(r2));
      weighted += w * params_.field->get(P, b, 0);
      sum += w;
    }
    // Each particle is owned by one rank: the sums over all ranks' owned particles.
    weighted = world().sum(weighted), sum = world().sum(sum);
    return sum > 0.0 ? weighted / sum : 0.0;
  });
}

std::vector<double> ComputeSphProbe::values(const System&) const {
  throw RunError(fmt::format("compute {}: sph/probe gives one number, not one per particle", id()));
}

}  // namespace sph
