#include "sph/force_loop.h"

#include <array>
#include <cmath>
#include <utility>

#include "sph/kernels.h"
#include "sph/pair_arrays.h"

namespace sph {

namespace {
// The pair terms a scene can switch on, one bit each: the loop is instantiated for every
// combination so that a term that is off costs nothing.
enum Term : unsigned {
  kArtVisc = 1u << 0,
  kTensCorr = 1u << 1,
  kLaminar = 1u << 2,
  kContinuity = 1u << 3,
  kEnergy = 1u << 4,
  kDiffusion = 1u << 5,
  kAllTerms = 1u << 6,
};

struct LoopData {
  const PairArrays& A;
  const NeighborList& list;
  Particles& P;  // receives f, drho and de of the owned particles
  double h;
  // artVisc
  double alpha, beta, cab, eta2;
  // tensCorr: 1/W(Δp)
  double invWdp;
  // laminarVisc
  double nu;
  // δ-SPH
  double delta;
};

// The neighbour loop is written for the compiler's vectoriser: plain doubles from separate
// arrays (gathers by neighbour index), no branches (a pair beyond 2h, which the list holds
// within its skin, gets F = 0 and so contributes nothing; approaching/receding is a select),
// and sums as OpenMP simd reductions. Each owned particle sums over its full list and writes
// only itself, so threads never race and the result does not depend on the thread count.
template <int Dim, typename Kernel, unsigned Terms>
void pairLoop(const LoopData& d) {
  constexpr bool artVisc = Terms & kArtVisc, tensCorr = Terms & kTensCorr,
                 laminar = Terms & kLaminar, continuity = Terms & kContinuity,
                 energy = Terms & kEnergy, diffusion = Terms & kDiffusion;
  constexpr bool needVelocity = artVisc || laminar || continuity || energy;
  constexpr bool z = Dim == 3;
  const Kernel kernel(d.h);
  const double cut2 = 4.0 * d.h * d.h;
  const double laminarEta2 = 0.01 * d.h * d.h;
  // Monaghan (1992) eq. (4.1)-(4.2) with D = r² + η² and μ = h vr/D:
  //   Π = (−α c μ + β μ²)/ρ̄ = 2 (avLinear vr D + avQuadratic vr²)/(D² (ρa + ρb)), one division.
  const double avLinear = -d.alpha * d.cab * d.h, avQuadratic = d.beta * d.h * d.h;
  // Local copies: the vectoriser does not treat loads through `d` as loop invariants.
  const double eta2 = d.eta2, invWdp = d.invWdp, nu = d.nu, deltaH = d.delta * d.h;
  const PairArrays& A = d.A;
  const double *x0 = A.x[0].data(), *x1 = A.x[1].data(), *x2 = z ? A.x[2].data() : nullptr;
  const double *v0 = needVelocity ? A.v[0].data() : nullptr,
               *v1 = needVelocity ? A.v[1].data() : nullptr,
               *v2 = needVelocity && z ? A.v[2].data() : nullptr;
  const double *rho = A.rho.data(), *mass = A.mass.data(), *pr = A.pOverRho2.data();
  const double* R = tensCorr ? A.tensileR.data() : nullptr;
  const double* c = diffusion ? A.soundSpeed.data() : nullptr;
  const std::int64_t n = static_cast<std::int64_t>(d.P.owned());

  // firstprivate: a shared kernel object is read through a pointer in the outlined parallel
  // region, and GCC then leaves the neighbour loop scalar.
#pragma omp parallel for schedule(dynamic, 256) firstprivate(kernel)
  for (std::int64_t a = 0; a < n; ++a) {
    const double xa0 = x0[a], xa1 = x1[a], xa2 = z ? x2[a] : 0.0;
    const double va0 = needVelocity ? v0[a] : 0.0, va1 = needVelocity ? v1[a] : 0.0,
                 va2 = needVelocity && z ? v2[a] : 0.0;
    const double rhoa = rho[a], pra = pr[a], Ra = tensCorr ? R[a] : 0.0,
                 ca = diffusion ? c[a] : 0.0;
    double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
    const std::uint32_t* neighbor = d.list.begin(a);
    const std::int64_t count = d.list.end(a) - neighbor;
#pragma omp simd reduction(+ : f0, f1, f2, drho, de)
    for (std::int64_t k = 0; k < count; ++k) {
      const std::uint32_t b = neighbor[k];
      const double dx0 = xa0 - x0[b], dx1 = xa1 - x1[b], dx2 = z ? xa2 - x2[b] : 0.0;
      const double r2 = dx0 * dx0 + dx1 * dx1 + (z ? dx2 * dx2 : 0.0);
      const double r = std::sqrt(r2);
      // ∇_a W_ab = F x_ab.
      const double F = r2 < cut2 ? kernel.gradFactorInside(r) : 0.0;
      const double mb = mass[b];
      double scalar = pra + pr[b];
      double dv0 = 0.0, dv1 = 0.0, dv2 = 0.0, vr = 0.0, Pi = 0.0;
      if constexpr (needVelocity) {
        dv0 = va0 - v0[b], dv1 = va1 - v1[b];
        if constexpr (z) dv2 = va2 - v2[b];
        vr = dv0 * dx0 + dv1 * dx1 + (z ? dv2 * dx2 : 0.0);
      }
      if constexpr (artVisc) {
        // For approaching pairs only.
        const double D = r2 + eta2;
        const double candidate =
            2.0 * (avLinear * vr * D + avQuadratic * vr * vr) / (D * D * (rhoa + rho[b]));
        Pi = vr < 0.0 ? candidate : 0.0;
        scalar += Pi;
      }
      // de_a/dt = Σ_b m_b (P_a/ρ_a² + Π_ab/2) v_ab·∇_a W_ab: the pressure work is P_a/ρ_a² times
      // the particle's own dρ_a/dt (first law de = P/ρ² dρ; Monaghan 1992; Price 2012, J. Comput.
      // Phys. 231:759, from the Lagrangian), so e_a changes in proportion to itself and stays
      // positive. The average (P_a/ρ_a² + P_b/ρ_b²)/2 conserves the same total energy but lets a
      // cold particle beside a hot one lose energy to its neighbour's pressure and go negative
      // (share/validation/strong_shock: p < 0 within 7 steps).
      if constexpr (energy) de += mb * (pra + 0.5 * Pi) * F * vr;
      if constexpr (tensCorr) {
        // Monaghan (2000) eq. (3.13): R f^n with f = W(r)/W(Δp), n = 4 (F = 0 beyond 2h).
        const double f = kernel.WInside(r) * invWdp;
        const double fSquared = f * f;
        scalar += (Ra + R[b]) * fSquared * fSquared;
      }
      const double pressure = mb * scalar * F;
      f0 -= pressure * dx0, f1 -= pressure * dx1;
      if constexpr (z) f2 -= pressure * dx2;
      if constexpr (laminar) {
        const double l = mb * nu * (rhoa + rho[b]) / (rhoa * rho[b]) * F * r2 / (r2 + laminarEta2);
        f0 += l * dv0, f1 += l * dv1;
        if constexpr (z) f2 += l * dv2;
      }
      if constexpr (continuity) drho += mb * F * vr;
      // 2 δ h c̄_ab (ρ_a − ρ_b) F m_b/ρ_b with c̄_ab = (c_a + c_b)/2.
      if constexpr (diffusion) drho += deltaH * (ca + c[b]) * (rhoa - rho[b]) * F * mb / rho[b];
    }
    d.P.f[a] = mass[a] * Vec3(f0, f1, f2);
    if constexpr (continuity || diffusion) d.P.drho[a] = drho;
    if constexpr (energy) d.P.de[a] = de;
  }
}

using LoopFunction = void (*)(const LoopData&);

template <int Dim, typename Kernel, size_t... I>
constexpr std::array<LoopFunction, kAllTerms> loopTable(std::index_sequence<I...>) {
  return {&pairLoop<Dim, Kernel, static_cast<unsigned>(I)>...};
}

template <int Dim, typename Kernel>
LoopFunction selectLoop(unsigned terms) {
  static constexpr auto table = loopTable<Dim, Kernel>(std::make_index_sequence<kAllTerms>{});
  return table[terms];
}

// New densities of the group's owned particles from kernel sums over the list, self
// included: Σ_b m_b W_ab, divided for Shepard by Σ_b (m_b/ρ_b) W_ab (only computed then).
// All are computed from the old densities before any is replaced.
template <typename Kernel, bool Shepard>
void kernelSumDensity(Particles& P, const NeighborList& list, double h, std::uint32_t groupBit) {
  const Kernel kernel(h);
  const double w0 = kernel.W(0.0);
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  std::vector<double> rho(P.rho.begin(), P.rho.begin() + n);
#pragma omp parallel for schedule(dynamic, 128)
  for (std::int64_t a = 0; a < n; ++a) {
    if (!(P.groupMask[a] & groupBit)) continue;
    double m = P.mass[a] * w0, volume = Shepard ? P.mass[a] / P.rho[a] * w0 : 0.0;
    for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
      const double w = kernel.W((P.x[a] - P.x[*it]).norm());
      m += P.mass[*it] * w;
      if constexpr (Shepard) volume += P.mass[*it] / P.rho[*it] * w;
    }
    rho[a] = Shepard ? m / volume : m;
  }
  std::copy(rho.begin(), rho.end(), P.rho.begin());
}
}  // namespace

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP,
                       PairArrays& arrays) {
  unsigned terms = 0;
  PairArrays::Needs needs;
  LoopData data{arrays, list, P, pair.h, 0, 0, 0, 0, 0, 0, 0};
  if (pair.artVisc) {
    terms |= kArtVisc;
    data.alpha = pair.artVisc->alpha, data.beta = pair.artVisc->beta;
    data.cab = pair.artVisc->soundSpeed, data.eta2 = pair.artVisc->eta2;
  }
  if (pair.tensCorr) {
    terms |= kTensCorr;
    data.invWdp = 1.0 / kernelValue(pair.kernel, dimension, pair.h, deltaP);
    needs.tensile = true, needs.tensileEpsilon = pair.tensCorr->epsilon;
  }
  if (pair.laminarVisc) terms |= kLaminar, data.nu = pair.laminarVisc->nu;
  if (config.continuity) terms |= kContinuity;
  if (config.energy) terms |= kEnergy;
  if (config.diffusionDelta) {
    terms |= kDiffusion, data.delta = *config.diffusionDelta;
    needs.soundSpeed = true;
  }
  needs.velocity = terms & (kArtVisc | kLaminar | kContinuity | kEnergy);
  arrays.pack(P, dimension, needs);
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
    selectLoop<Kernel::dimension, Kernel>(terms)(data);
  });
}

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP) {
  PairArrays arrays;
  computePairForces(P, list, pair, config, dimension, deltaP, arrays);
}

void summationDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                      int dimension, std::uint32_t groupBit) {
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, false>(P, list, pair.h, groupBit);
  });
}

void shepardDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                    int dimension, std::uint32_t groupBit) {
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, true>(P, list, pair.h, groupBit);
  });
}

}  // namespace sph
