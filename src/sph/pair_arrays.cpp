#include "sph/pair_arrays.h"

#include <stdexcept>

namespace sph {

void PairArrays::pack(const Particles& P, int dimension, const Needs& needs,
                      const std::vector<std::uint32_t>* order, size_t padding) {
  if (dimension > P.dimension()) throw std::logic_error("PairArrays::pack: a 2D store for 3D");
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  const size_t total = static_cast<size_t>(n) + padding;
  const auto size = [total, padding](std::vector<double>& field, double value) {
    field.resize(total);
    std::fill(field.end() - static_cast<std::ptrdiff_t>(padding), field.end(), value);
  };
  // Far but finite, so that r² stays finite and the padding falls outside 2h.
  constexpr double kFar = 1e30;
  for (int d = 0; d < dimension; ++d) {
    size(x[d], kFar);
    if (needs.velocity) size(v[d], 0.0);
  }
  size(rho, 1.0), size(mass, 0.0), size(pOverRho2, 0.0);
  if (needs.tensile) size(tensileR, 0.0);
  if (needs.diffusion) size(soundSpeed, 0.0), size(volume, 0.0);
  const std::uint32_t* from = order ? order->data() : nullptr;
  const auto px = P.x.pointers(), pv = P.v.pointers();
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    const size_t i = from ? from[k] : static_cast<size_t>(k);
    for (int d = 0; d < dimension; ++d) {
      x[d][k] = px[d][i];
      if (needs.velocity) v[d][k] = pv[d][i];
    }
    const double r = P.rho[i], p = P.p[i], inverseRho2 = 1.0 / (r * r);
    rho[k] = r;
    mass[k] = P.mass[i];
    pOverRho2[k] = p * inverseRho2;
    if (needs.tensile) tensileR[k] = p < 0.0 ? -needs.tensileEpsilon * p * inverseRho2 : 0.0;
    if (needs.diffusion) soundSpeed[k] = P.soundSpeed[i], volume[k] = P.mass[i] / r;
  }
}

}  // namespace sph
