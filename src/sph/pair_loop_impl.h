#pragma once
// The pair loop itself: its terms and its three traversals, included only by the translation
// units that instantiate it (pair_loop_*.cpp, one per kernel and dimension).
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "sph/pair_loop.h"

namespace sph::pair_loop {

struct Sums {
  double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
};

// The pair terms of one scene with everything they read hoisted: the array pointers and the
// constants. `pair` is one pair's contribution; sumList and sumRuns add a centre particle's
// pairs over either neighbour structure. A run includes the centre particle itself, whose
// x_ab = 0 and v_ab = 0 make every term zero. The neighbour loop is written for the compiler's
// vectoriser: plain doubles from separate arrays, no branches (a pair beyond 2h, or a masked lane,
// gets F = 0 and contributes nothing; approaching/receding is a select) and sums as OpenMP simd
// reductions. Each owned particle sums over all its neighbours and writes only itself, so threads
// never race and the result does not depend on the thread count.
template <typename Kernel, unsigned Terms>
class PairTerms {
 public:
  static constexpr int Dim = Kernel::dimension;
  static constexpr bool artVisc = Terms & kArtVisc, tensCorr = Terms & kTensCorr,
                        laminar = Terms & kLaminar, continuity = Terms & kContinuity,
                        energy = Terms & kEnergy, diffusion = Terms & kDiffusion;
  static constexpr bool needVelocity = artVisc || laminar || continuity || energy;
  static constexpr bool z = Dim == 3;

  explicit PairTerms(const LoopData& d)
      : kernel(d.h),
        cut2(4.0 * d.h * d.h),
        laminarEta2(0.01 * d.h * d.h),
        // Monaghan (1992) eq. (4.1)-(4.2) with D = r² + η² and μ = h vr/D:
        //   Π = (−α c μ + β μ²)/ρ̄ = 2 (avLinear vr D + avQuadratic vr²)/(D² (ρa + ρb)).
        avLinear(-d.alpha * d.cab * d.h),
        avQuadratic(d.beta * d.h * d.h),
        eta2(d.eta2),
        invWdp(d.invWdp),
        nu(d.nu),
        deltaH(d.delta * d.h),
        x0(d.A.view.x[0]),
        x1(d.A.view.x[1]),
        x2(z ? d.A.view.x[2] : nullptr),
        v0(needVelocity ? d.A.view.v[0] : nullptr),
        v1(needVelocity ? d.A.view.v[1] : nullptr),
        v2(needVelocity && z ? d.A.view.v[2] : nullptr),
        rho(d.A.view.rho),
        mass(d.A.view.mass),
        pr(d.A.view.pOverRho2),
        R(tensCorr ? d.A.view.tensileR : nullptr),
        c(diffusion ? d.A.view.soundSpeed : nullptr),
        volume(diffusion ? d.A.view.volume : nullptr) {}

  // The centre particle's values, read once for all its pairs.
  struct Centre {
    double x0, x1, x2, v0, v1, v2, rho, pr, R, c, mass, volume;
  };
  Centre centre(std::int64_t a) const {
    return {x0[a],
            x1[a],
            z ? x2[a] : 0.0,
            needVelocity ? v0[a] : 0.0,
            needVelocity ? v1[a] : 0.0,
            needVelocity && z ? v2[a] : 0.0,
            rho[a],
            pr[a],
            tensCorr ? R[a] : 0.0,
            diffusion ? c[a] : 0.0,
            mass[a],
            diffusion ? volume[a] : 0.0};
  }

  // One pair's terms before the masses are applied, split so that both particles' shares
  // follow: s is antisymmetric (a gets m_b s, b gets −m_a s, so that f = m dv/dt of the pair
  // sums to zero), continuity's F v_ab·x_ab is symmetric (a gets m_b times it, b m_a), δ-SPH's
  // δ h c̄ (ρ_a − ρ_b) F is antisymmetric (a gets V_b times it, b −V_a) and the energy shares
  // are (P/ρ² + Π/2) F v_ab·x_ab of each side. All zero unless `valid` and r < 2h.
  struct Pieces {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, continuity = 0.0, diffusion = 0.0, energyA = 0.0,
           energyB = 0.0;
  };
  [[gnu::always_inline]] Pieces pieces(const Centre& a, std::int64_t b, bool valid) const {
    Pieces out;
    const double dx0 = a.x0 - x0[b], dx1 = a.x1 - x1[b], dx2 = z ? a.x2 - x2[b] : 0.0;
    const double r2 = dx0 * dx0 + dx1 * dx1 + (z ? dx2 * dx2 : 0.0);
    const double r = std::sqrt(r2);
    const bool inside = valid & (r2 < cut2);
    // ∇_a W_ab = F x_ab.
    const double F = inside ? kernel.gradFactorInside(r) : 0.0;
    double scalar = a.pr + pr[b];
    double dv0 = 0.0, dv1 = 0.0, dv2 = 0.0, vr = 0.0, Pi = 0.0;
    if constexpr (needVelocity) {
      dv0 = a.v0 - v0[b], dv1 = a.v1 - v1[b];
      if constexpr (z) dv2 = a.v2 - v2[b];
      vr = dv0 * dx0 + dv1 * dx1 + (z ? dv2 * dx2 : 0.0);
    }
    if constexpr (artVisc) {
      // For approaching pairs only.
      const double D = r2 + eta2;
      const double candidate =
          2.0 * (avLinear * vr * D + avQuadratic * vr * vr) / (D * D * (a.rho + rho[b]));
      Pi = vr < 0.0 ? candidate : 0.0;
      scalar += Pi;
    }
    // de_a/dt = Σ_b m_b (P_a/ρ_a² + Π_ab/2) v_ab·∇_a W_ab: the pressure work is P_a/ρ_a² times
    // the particle's own dρ_a/dt (first law de = P/ρ² dρ; Monaghan 1992; Price 2012, J. Comput.
    // Phys. 231:759, from the Lagrangian), so e_a changes in proportion to itself and stays
    // positive. The average (P_a/ρ_a² + P_b/ρ_b²)/2 conserves the same total energy but lets a
    // cold particle beside a hot one lose energy to its neighbour's pressure and go negative
    // (share/validation/strong_shock: p < 0 within 7 steps).
    if constexpr (energy) {
      const double work = F * vr;
      out.energyA = (a.pr + 0.5 * Pi) * work, out.energyB = (pr[b] + 0.5 * Pi) * work;
    }
    if constexpr (tensCorr) {
      // Monaghan (2000) eq. (3.13): R f^n with f = W(r)/W(Δp), n = 4. A select, not F = 0
      // alone: W's polynomial far outside 2h (padding entries) overflows to inf, and 0·inf.
      const double f = inside ? kernel.WInside(r) * invWdp : 0.0;
      const double fSquared = f * f;
      scalar += (a.R + R[b]) * fSquared * fSquared;
    }
    const double pressure = scalar * F;
    out.s0 = -pressure * dx0, out.s1 = -pressure * dx1;
    if constexpr (z) out.s2 = -pressure * dx2;
    if constexpr (laminar) {
      const double l = nu * (a.rho + rho[b]) / (a.rho * rho[b]) * F * r2 / (r2 + laminarEta2);
      out.s0 += l * dv0, out.s1 += l * dv1;
      if constexpr (z) out.s2 += l * dv2;
    }
    if constexpr (continuity) out.continuity = F * vr;
    // δ h (c_a + c_b) (ρ_a − ρ_b) F = 2 δ h c̄_ab (ρ_a − ρ_b) F.
    if constexpr (diffusion) out.diffusion = deltaH * (a.c + c[b]) * (a.rho - rho[b]) * F;
    return out;
  }

  // What the pair (a, b) adds to a's sums.
  [[gnu::always_inline]] Sums pair(const Centre& a, std::int64_t b, bool valid) const {
    const Pieces p = pieces(a, b, valid);
    const double mb = mass[b];
    Sums out;
    out.f0 = mb * p.s0, out.f1 = mb * p.s1;
    if constexpr (z) out.f2 = mb * p.s2;
    if constexpr (continuity) out.drho += mb * p.continuity;
    if constexpr (diffusion) out.drho += p.diffusion * volume[b];
    if constexpr (energy) out.de = mb * p.energyA;
    return out;
  }

  // Over an index list: gathers by neighbour index.
  [[gnu::always_inline]] void sumList(std::int64_t a, const std::uint32_t* neighbor,
                                      std::int64_t count, Sums& sums) const {
    const Centre ca = centre(a);
    double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
#pragma omp simd reduction(+ : f0, f1, f2, drho, de)
    for (std::int64_t k = 0; k < count; ++k) {
      const Sums p = pair(ca, neighbor[k], true);
      f0 += p.f0, f1 += p.f1, f2 += p.f2, drho += p.drho, de += p.de;
    }
    sums.f0 += f0, sums.f1 += f1, sums.f2 += f2, sums.drho += drho, sums.de += de;
  }

  // Over sorted runs: unit-stride loads. With AVX-512 each run is rounded up to whole vectors
  // of kLanes with the lanes past its end masked (the arrays carry padding entries at the
  // end), so there is no scalar remainder loop (masked lanes are nearly free there). Without
  // AVX-512, where vectors hold 2 or 4 doubles and a select computes both sides, rounding up
  // to 8 wastes lanes: each run ends at its last candidate and the compiler adds the
  // remainder (on AMD Zen 1, 1.14 times faster per step with ghosts).
#if defined(__AVX512F__)
  static constexpr std::int64_t kLanes = 8;
#else
  static constexpr std::int64_t kLanes = 1;
#endif
  [[gnu::always_inline]] void sumRuns(std::int64_t a, const NeighborRanges::Run* run, int runs,
                                      Sums& sums) const {
    const Centre ca = centre(a);
    for (int r = 0; r < runs; ++r) {
      const std::int64_t start = run[r].start, length = run[r].length;
      const std::int64_t count = (length + kLanes - 1) / kLanes * kLanes;
      double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
#pragma omp simd reduction(+ : f0, f1, f2, drho, de)
      for (std::int64_t k = 0; k < count; ++k) {
        const Sums p = pair(ca, start + k, kLanes == 1 || k < length);
        f0 += p.f0, f1 += p.f1, f2 += p.f2, drho += p.drho, de += p.de;
      }
      sums.f0 += f0, sums.f1 += f1, sums.f2 += f2, sums.drho += drho, sums.de += de;
    }
  }

  // Newton's third law over sorted runs: the centre (sorted position a) visits only the
  // candidates after it, so each pair is evaluated once, and adds the pair's share of the
  // other particle into `out` at its position. Those positions lie in a's own column or in
  // later neighbouring columns (NeighborRanges::columnsByColour). Unlike sumRuns, the loop
  // stops at the run's end and leaves the remainder to the compiler: entries past the end may
  // belong to a column that another thread is writing, so they must not be stored to, even
  // with zero, and masked stores cost more than the remainder (on AMD Zen 1, without
  // AVX-512, the whole step took 1.45 times as long with them). The centre's own sums go to
  // out at a when it is done.
  [[gnu::always_inline]] void sumHalfRuns(std::int64_t a, const NeighborRanges::Run* run, int runs,
                                          const Reactions& out) const {
    const Centre ca = centre(a);
    double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
    for (int r = 0; r < runs; ++r) {
      const std::int64_t begin = std::max<std::int64_t>(run[r].start, a + 1);
      const std::int64_t length = static_cast<std::int64_t>(run[r].start) + run[r].length - begin;
      if (length <= 0) continue;
      double* const o0 = out.f0 + begin;
      double* const o1 = out.f1 + begin;
      double* const o2 = z ? out.f2 + begin : nullptr;
      double* const oRho = continuity || diffusion ? out.drho + begin : nullptr;
      double* const oE = energy ? out.de + begin : nullptr;
#pragma omp simd reduction(+ : f0, f1, f2, drho, de)
      for (std::int64_t k = 0; k < length; ++k) {
        const std::int64_t b = begin + k;
        const Pieces p = pieces(ca, b, true);
        const double mb = mass[b];
        f0 += mb * p.s0, f1 += mb * p.s1;
        if constexpr (z) f2 += mb * p.s2;
        double rhoA = 0.0, rhoB = 0.0;
        if constexpr (continuity) rhoA += mb * p.continuity, rhoB += ca.mass * p.continuity;
        if constexpr (diffusion) rhoA += p.diffusion * volume[b], rhoB -= p.diffusion * ca.volume;
        if constexpr (continuity || diffusion) drho += rhoA;
        if constexpr (energy) de += mb * p.energyA;
        o0[k] -= ca.mass * p.s0, o1[k] -= ca.mass * p.s1;
        if constexpr (z) o2[k] -= ca.mass * p.s2;
        if constexpr (continuity || diffusion) oRho[k] += rhoB;
        if constexpr (energy) oE[k] += ca.mass * p.energyB;
      }
    }
    out.f0[a] += f0, out.f1[a] += f1;
    if constexpr (z) out.f2[a] += f2;
    if constexpr (continuity || diffusion) out.drho[a] += drho;
    if constexpr (energy) out.de[a] += de;
  }

  // Writes the half-pair sums of owned particle i, whose sorted position is a.
  void storeReactions(Particles& P, size_t i, std::int64_t a, const Reactions& s) const {
    P.f[i] = mass[a] * Vec3(s.f0[a], s.f1[a], z ? s.f2[a] : 0.0);
    if constexpr (continuity || diffusion) P.drho[i] = s.drho[a];
    if constexpr (energy) P.de[i] = s.de[a];
  }

  // Writes the sums of owned particle i, whose arrays entry is a.
  void store(Particles& P, size_t i, std::int64_t a, const Sums& s) const {
    P.f[i] = mass[a] * Vec3(s.f0, s.f1, s.f2);
    if constexpr (continuity || diffusion) P.drho[i] = s.drho;
    if constexpr (energy) P.de[i] = s.de;
  }

 private:
  Kernel kernel;
  double cut2, laminarEta2, avLinear, avQuadratic, eta2, invWdp, nu, deltaH;
  const double *x0, *x1, *x2, *v0, *v1, *v2, *rho, *mass, *pr, *R, *c, *volume;
};

// firstprivate(terms): a shared object is read through a pointer in the outlined parallel
// region, and GCC then leaves the neighbour loop scalar.

// Over the index list: gathers by neighbour index; arrays in particle order.
template <typename Kernel, unsigned Terms>
void listLoop(const LoopData& d) {
  const PairTerms<Kernel, Terms> terms(d);
  const NeighborList& list = *d.list;
  const std::int64_t n = static_cast<std::int64_t>(d.P.owned());
#pragma omp parallel for schedule(dynamic, 256) firstprivate(terms)
  for (std::int64_t a = 0; a < n; ++a) {
    const std::uint32_t* neighbor = list.begin(a);
    const std::int64_t count = list.end(a) - neighbor;
    Sums sums;
    terms.sumList(a, neighbor, count, sums);
    terms.store(d.P, a, a, sums);
  }
}

// Over the sorted runs: unit-stride loads.
template <typename Kernel, unsigned Terms>
void rangeLoop(const LoopData& d) {
  const PairTerms<Kernel, Terms> terms(d);
  const NeighborRanges& ranges = *d.ranges;
  const int runs = ranges.runsPerParticle();
  const std::int64_t n = static_cast<std::int64_t>(d.P.owned());
#pragma omp parallel for schedule(dynamic, 256) firstprivate(terms)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t a = ranges.sortedIndex(i);
    Sums sums;
    terms.sumRuns(a, ranges.runs(i), runs, sums);
    terms.store(d.P, i, a, sums);
  }
}

// Over the sorted runs with Newton's third law: each pair once, its reaction added to the
// later particle. The columns of one colour run in parallel, the colours one after another,
// and each column in sorted order by one thread, so the order of every sum, and the result,
// does not depend on the thread count. Only without ghosts: a ghost's share would belong to
// its source, and a pair with a ghost would also be met from the other side of the box.
template <typename Kernel, unsigned Terms>
void halfRangeLoop(const LoopData& d) {
  const PairTerms<Kernel, Terms> terms(d);
  const NeighborRanges& ranges = *d.ranges;
  const Reactions out = d.reactions;
  const int runs = ranges.runsPerParticle();
  const std::uint32_t* order = ranges.order().data();
  const std::int64_t n = static_cast<std::int64_t>(d.P.owned());
  constexpr bool z = PairTerms<Kernel, Terms>::z;
  constexpr bool density = (Terms & kContinuity) || (Terms & kDiffusion);
  constexpr bool energy = Terms & kEnergy;
#pragma omp parallel firstprivate(terms)
  {
#pragma omp for schedule(static)
    for (std::int64_t a = 0; a < n; ++a) {
      out.f0[a] = 0.0, out.f1[a] = 0.0;
      if constexpr (z) out.f2[a] = 0.0;
      if constexpr (density) out.drho[a] = 0.0;
      if constexpr (energy) out.de[a] = 0.0;
    }
    for (const std::vector<std::uint32_t>& columns : ranges.columnsByColour()) {
      const std::int64_t count = static_cast<std::int64_t>(columns.size());
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t j = 0; j < count; ++j) {
        const std::int64_t end = ranges.columnStart(columns[j] + 1);
        for (std::int64_t a = ranges.columnStart(columns[j]); a < end; ++a) {
          terms.sumHalfRuns(a, ranges.runs(order[a]), runs, out);
        }
      }
    }
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      terms.storeReactions(d.P, static_cast<size_t>(i), ranges.sortedIndex(i), out);
    }
  }
}

template <typename Kernel, Traversal T, size_t... I>
constexpr std::array<LoopFunction, kAllTerms> loopTable(std::index_sequence<I...>) {
  if constexpr (T == Traversal::HalfRuns) {
    return {&halfRangeLoop<Kernel, static_cast<unsigned>(I)>...};
  } else if constexpr (T == Traversal::Runs) {
    return {&rangeLoop<Kernel, static_cast<unsigned>(I)>...};
  } else {
    return {&listLoop<Kernel, static_cast<unsigned>(I)>...};
  }
}

template <typename Kernel>
LoopFunction selectLoop(Traversal traversal, unsigned terms) {
  static constexpr auto list =
      loopTable<Kernel, Traversal::List>(std::make_index_sequence<kAllTerms>{});
  static constexpr auto runs =
      loopTable<Kernel, Traversal::Runs>(std::make_index_sequence<kAllTerms>{});
  static constexpr auto half =
      loopTable<Kernel, Traversal::HalfRuns>(std::make_index_sequence<kAllTerms>{});
  switch (traversal) {
    case Traversal::List:
      return list[terms];
    case Traversal::Runs:
      return runs[terms];
    case Traversal::HalfRuns:
      return half[terms];
  }
  return nullptr;
}

}  // namespace sph::pair_loop
