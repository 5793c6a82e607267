#include "sph/pair_arrays.h"

#include <stdexcept>

#include "core/thread_share.h"

namespace sph {

namespace {
void release(std::vector<double>& field) {
  std::vector<double>().swap(field);
}
}  // namespace

void PairArrays::pack(const Particles& P, int dimension, const Needs& needs,
                      const std::vector<std::uint32_t>* order, size_t padding) {
  if (dimension > P.dimension()) throw std::logic_error("PairArrays::pack: a 2D store for 3D");
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  const size_t total = static_cast<size_t>(n) + padding;
  const auto size = [total, padding](std::vector<double>& field, double value) {
    field.resize(total);
    std::fill(field.end() - static_cast<std::ptrdiff_t>(padding), field.end(), value);
    return field.data();
  };
  // In the store's own order and without padding, the loop reads x, v, ρ, m and c where they
  // are: copies would only cost memory (48 bytes a particle in 2D, 64 in 3D, 8 more for c).
  const bool inPlace = !order && padding == 0;
  // Far but finite, so that r² stays finite and the padding falls outside 2h.
  constexpr double kFar = 1e30;
  const auto px = P.x.pointers(), pv = P.v.pointers();
  view = View{};
  view.entries = static_cast<std::int64_t>(total);
  for (int d = 0; d < 3; ++d) {
    if (inPlace || d >= dimension) release(x[d]);
    if (inPlace || d >= dimension || !needs.velocity) release(v[d]);
  }
  for (int d = 0; d < dimension; ++d) {
    view.x[d] = inPlace ? px[d] : size(x[d], kFar);
    if (needs.velocity) view.v[d] = inPlace ? pv[d] : size(v[d], 0.0);
  }
  if (inPlace) release(rho), release(mass);
  view.rho = inPlace ? P.rho.data() : size(rho, 1.0);
  view.mass = inPlace ? P.mass.data() : size(mass, 0.0);
  view.pOverRho2 = size(pOverRho2, 0.0);
  if (needs.tensile) {
    view.tensileR = size(tensileR, 0.0);
  } else {
    release(tensileR);
  }
  if (needs.soundSpeed) {
    if (inPlace) release(soundSpeed);
    view.soundSpeed = inPlace ? P.soundSpeed.data() : size(soundSpeed, 0.0);
  } else {
    release(soundSpeed);
  }
  if (needs.internalEnergy) {
    if (inPlace) release(e);
    view.e = inPlace ? P.e.data() : size(e, 0.0);
  } else {
    release(e);
  }
  if (needs.volume) {
    view.volume = size(volume, 0.0);
  } else {
    release(volume);
  }
  // xx, yy, xy, then zz, xz, yz in 3D: the diagonal ones first.
  const int components = dimension == 3 ? 6 : 3;
  for (int c = 0; c < 6; ++c) {
    std::vector<double>& field = halfL[static_cast<size_t>(c)];
    if (!needs.gradientCorrection || c >= components) {
      release(field);
      continue;
    }
    const bool diagonal = c < 2 || c == 3;
    field.assign(total, diagonal ? 0.5 : 0.0);
    view.halfL[c] = field.data();
  }
  const std::uint32_t* from = order ? order->data() : nullptr;
  // Plain pointers and one loop per array, so that each vectorises (in the particles' order;
  // through `from`, gathers); all in one parallel region.
  const double *const rhoP = P.rho.data(), *const pP = P.p.data(), *const massP = P.mass.data(),
                      *const cP = P.soundSpeed.data(), *const eP = P.e.data();
  double* const pr = pOverRho2.data();
  const double offset = needs.pressureOffset, epsilon = needs.tensileEpsilon;
#pragma omp parallel
  {
    const IndexShare share = threadShare(n);
    const auto each = [&](auto&& f) {
      if (from) {
        for (std::int64_t k = share.begin; k < share.end; ++k) f(k, from[k]);
      } else {
#pragma omp simd
        for (std::int64_t k = share.begin; k < share.end; ++k) f(k, k);
      }
    };
    if (!inPlace) {
      for (int d = 0; d < dimension; ++d) {
        double* const to = x[d].data();
        const double* const in = px[d];
        each([&](std::int64_t k, std::int64_t i) { to[k] = in[i]; });
        if (needs.velocity) {
          double* const toV = v[d].data();
          const double* const inV = pv[d];
          each([&](std::int64_t k, std::int64_t i) { toV[k] = inV[i]; });
        }
      }
      double *const toRho = rho.data(), *const toMass = mass.data();
      each([&](std::int64_t k, std::int64_t i) { toRho[k] = rhoP[i], toMass[k] = massP[i]; });
      if (needs.soundSpeed) {
        double* const to = soundSpeed.data();
        each([&](std::int64_t k, std::int64_t i) { to[k] = cP[i]; });
      }
      if (needs.internalEnergy) {
        double* const to = e.data();
        each([&](std::int64_t k, std::int64_t i) { to[k] = eP[i]; });
      }
    }
    each([&](std::int64_t k, std::int64_t i) {
      const double r = rhoP[i];
      pr[k] = pP[i] * (1.0 / (r * r)) + offset;
    });
    if (needs.tensile) {
      double* const R = tensileR.data();
      each([&](std::int64_t k, std::int64_t i) {
        const double r = rhoP[i], p = pP[i];
        R[k] = p < 0.0 ? -epsilon * p * (1.0 / (r * r)) : 0.0;
      });
    }
    if (needs.volume) {
      double* const V = volume.data();
      each([&](std::int64_t k, std::int64_t i) { V[k] = massP[i] / rhoP[i]; });
    }
  }
}

}  // namespace sph
