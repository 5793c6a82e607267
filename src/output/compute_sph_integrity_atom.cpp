#include "output/compute_sph_integrity_atom.h"

#include <fmt/format.h>

#include "core/error.h"
#include "output/neighbor_sum.h"
#include "state/system.h"

namespace sph {

std::string ComputeSphIntegrityAtom::describe() const {
  return fmt::format("sph/integrity/atom: per-particle sum_b V_b W_ab of group {}", group());
}

double ComputeSphIntegrityAtom::scalar(const System&) const {
  throw RunError(fmt::format("compute {}: sph/integrity/atom gives one value per particle", id()));
}

std::vector<double> ComputeSphIntegrityAtom::values(const System& system) const {
  if (!system.pair) {
    throw RunError(fmt::format(
        "compute {}: sph/integrity/atom needs a pair_style sph (for the kernel and H)", id()));
  }
  const Particles& P = system.particles;
  std::vector<double> volume(P.owned(), 0.0);
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.rho[i] > 0.0) volume[i] = P.mass[i] / P.rho[i];
  }
  std::vector<double> sum = neighborKernelSum(P, system.box, system.dimension, system.pair->kernel,
                                              system.pair->h, volume);
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) sum[i] = 0.0;
  }
  return sum;
}

}  // namespace sph
