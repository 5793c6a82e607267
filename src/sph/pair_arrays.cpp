#include "sph/pair_arrays.h"

namespace sph {

void PairArrays::pack(const Particles& P, int dimension, const Needs& needs) {
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  const auto size = [n](std::vector<double>& field) { field.resize(static_cast<size_t>(n)); };
  for (int d = 0; d < dimension; ++d) {
    size(x[d]);
    if (needs.velocity) size(v[d]);
  }
  size(rho), size(mass), size(pOverRho2);
  if (needs.tensile) size(tensileR);
  if (needs.soundSpeed) size(soundSpeed);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    for (int d = 0; d < dimension; ++d) {
      x[d][i] = P.x[i][d];
      if (needs.velocity) v[d][i] = P.v[i][d];
    }
    const double r = P.rho[i], p = P.p[i], inverseRho2 = 1.0 / (r * r);
    rho[i] = r;
    mass[i] = P.mass[i];
    pOverRho2[i] = p * inverseRho2;
    if (needs.tensile) tensileR[i] = p < 0.0 ? -needs.tensileEpsilon * p * inverseRho2 : 0.0;
    if (needs.soundSpeed) soundSpeed[i] = P.soundSpeed[i];
  }
}

}  // namespace sph
