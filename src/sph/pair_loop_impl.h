#pragma once
// The pair loop itself: its terms and its two traversals, included only by the translation
// units that instantiate it (pair_loop_*.cpp, one per kernel and dimension).
#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <type_traits>
#include <utility>

#include "sph/pair_loop.h"
#include "sph/pair_terms/pair_term_list.h"

namespace sph::pair_loop {

struct Sums {
  double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
};

// The pair terms of one scene with everything they read hoisted: the array pointers and the
// constants. `pieces` is one pair's contribution; sumList adds a centre particle's pairs over
// an index list, and sumCluster an i-cluster's over its cluster pairs. The lanes are written for
// the compiler's vectoriser: plain doubles from separate arrays, no branches (a pair beyond 2h,
// or a masked lane, gets F = 0 and contributes nothing; approaching/receding is a select).
// OneMass: every particle has the same mass m (PhysicsConfig::oneMass), so that the masses
// leave the cluster traversal's sums (f_a = m² Σ_b s_ab, and the mass-weighted rates take m
// once at the store): the rows then add where they would multiply and add, which moves a
// quarter of their work off the multiply pipes that set their pace.
template <typename Kernel, unsigned Terms, bool OneMass = false>
class PairTerms {
 public:
  static constexpr int Dim = Kernel::dimension;
  // The generic loop compiles every term in and reads which are on at run time.
  static constexpr bool generic = Terms == kGeneric;
  static constexpr unsigned kBits = generic ? kAllTerms : Terms;
  static constexpr TermReads reads = PairTermTypes::reads(kBits);
  static constexpr TermWrites writes = PairTermTypes::writes(kBits);
  static constexpr bool needVelocity = reads.velocity, tensileR = reads.tensileR,
                        soundSpeed = reads.soundSpeed, volumes = reads.volume,
                        internalEnergy = reads.internalEnergy, corrected = reads.gradientCorrection;
  static constexpr bool byMass = writes.densityByMass, byVolume = writes.densityByVolume,
                        density = writes.density(), energy = writes.energy,
                        momentum = writes.momentum;
  // The pressure force: compiled in, or in the generic loop weighted by PressureTerm::weight.
  static constexpr bool pressure = (kBits & PairTermTypes::bit<PressureTerm>()) != 0;
  static_assert(PairTermTypes::bit<PressureTerm>() == 1, "PressureTerm is the first term");
  static constexpr bool z = Dim == 3;
  // With one mass the continuity sum leaves out m_b, unless δ-SPH's volume-weighted pieces
  // share its sum (then m_b stays).
  static constexpr bool massFreeDensity = OneMass && !byVolume;
  static constexpr int kTile = ClusterPairs::kClusterSize;
  // The j windows of the tile this many tiles ahead are prefetched, in 2D, where the arrays the
  // tiles read outgrow the caches (kPrefetchBytes): there the hardware's prefetchers, which
  // follow the few streams of sorted columns, leave the tiles waiting on their j loads. In 3D
  // a tile's work hides the loads, and the prefetches only cost instructions.
  static constexpr std::uint32_t kAhead = 8;
  static constexpr std::int64_t kPrefetchBytes = std::int64_t{8} << 20;
  // An export slot holds only the fields this loop sums, one after the other.
  static constexpr int slotFields = (momentum ? Dim : 0) + (density ? 1 : 0) + (energy ? 1 : 0);
  static Reactions slotReactions(double* exports, std::uint32_t slot) {
    double* next = exports + static_cast<size_t>(slot) * slotFields * kTile;
    const auto take = [&](bool used) {
      double* field = used ? next : nullptr;
      if (used) next += kTile;
      return field;
    };
    double* f0 = take(momentum);
    double* f1 = take(momentum);
    double* f2 = take(momentum && z);
    double* drho = take(density);
    return {f0, f1, f2, drho, take(energy)};
  }

  explicit PairTerms(const LoopData& d)
      : kernel(d.source.pair.h),
        cut2(4.0 * d.source.pair.h * d.source.pair.h),
        storeDensity(PairTermTypes::writes(d.terms).density()),
        storeEnergy(PairTermTypes::writes(d.terms).energy),
        x0(d.A.view.x[0]),
        x1(d.A.view.x[1]),
        x2(z ? d.A.view.x[2] : nullptr),
        v0(needVelocity ? d.A.view.v[0] : nullptr),
        v1(needVelocity ? d.A.view.v[1] : nullptr),
        v2(needVelocity && z ? d.A.view.v[2] : nullptr),
        rho(d.A.view.rho),
        mass(d.A.view.mass),
        pr(d.A.view.pOverRho2),
        R(tensileR ? d.A.view.tensileR : nullptr),
        c(soundSpeed ? d.A.view.soundSpeed : nullptr),
        volume(volumes ? d.A.view.volume : nullptr),
        e(internalEnergy ? d.A.view.e : nullptr),
        L_(correctionArrays(d)),
        terms_(evaluators(d, std::make_index_sequence<PairTermTypes::kCount>{})) {
    if constexpr (Dim == 2) {
      const double* const read[] = {x0, x1, v0, v1,     rho, OneMass ? nullptr : mass,
                                    pr, R,  c,  volume, e};
      static_assert(std::size(read) <= kPrefetchedMax);
      for (const double* field : read) {
        if (field) prefetched_[prefetchedFields_++] = field;
      }
      const auto bytes =
          d.A.view.entries * prefetchedFields_ * static_cast<std::int64_t>(sizeof(double));
      if (bytes < kPrefetchBytes) prefetchedFields_ = 0;
    }
  }

  // ½ L_a, and the arrays of ½ L, only where the loop reads the correction (empty members
  // otherwise, so that the loops without it hold and copy no more than before).
  struct Correction {
    double Lxx, Lyy, Lxy, Lzz, Lxz, Lyz;
  };
  struct CorrectionArrays {
    const double *Lxx, *Lyy, *Lxy, *Lzz, *Lxz, *Lyz;
  };
  struct NoCorrection {};
  using CorrectionView = std::conditional_t<corrected, CorrectionArrays, NoCorrection>;
  static CorrectionView correctionArrays(const LoopData& d) {
    if constexpr (corrected) {
      const auto& L = d.A.view.halfL;
      return {L[0], L[1], L[2], z ? L[3] : nullptr, z ? L[4] : nullptr, z ? L[5] : nullptr};
    } else {
      return {};
    }
  }
  // The centre particle's values, read once for all its pairs.
  struct Centre {
    double x0, x1, x2, v0, v1, v2, rho, pr, R, c, mass, volume, e;
    [[no_unique_address]] std::conditional_t<corrected, Correction, NoCorrection> L;
  };
  // Written field by field in place: a Centre built elsewhere and copied is read back as wide
  // loads of narrow stores, which the core cannot forward (a stall per centre).
  void fillCentre(Centre& out, std::int64_t a) const {
    out.x0 = x0[a], out.x1 = x1[a], out.x2 = z ? x2[a] : 0.0;
    out.v0 = needVelocity ? v0[a] : 0.0, out.v1 = needVelocity ? v1[a] : 0.0;
    out.v2 = needVelocity && z ? v2[a] : 0.0;
    out.rho = rho[a], out.pr = pr[a], out.mass = mass[a];
    out.R = tensileR ? R[a] : 0.0, out.c = soundSpeed ? c[a] : 0.0;
    out.volume = volumes ? volume[a] : 0.0, out.e = internalEnergy ? e[a] : 0.0;
    if constexpr (corrected) {
      out.L.Lxx = L_.Lxx[a], out.L.Lyy = L_.Lyy[a], out.L.Lxy = L_.Lxy[a];
      out.L.Lzz = z ? L_.Lzz[a] : 0.5, out.L.Lxz = z ? L_.Lxz[a] : 0.0;
      out.L.Lyz = z ? L_.Lyz[a] : 0.0;
    }
  }
  Centre centre(std::int64_t a) const {
    Centre out;
    fillCentre(out, a);
    return out;
  }

  // One pair's terms before the masses are applied, split so that both particles' shares
  // follow: s is antisymmetric (a gets m_b s, b gets −m_a s, so that f = m dv/dt of the pair
  // sums to zero), the density pieces are symmetric by mass or antisymmetric by volume (see
  // PairLane) and the energy shares are each side's own. All zero unless `valid` and r < 2h.
  // Every term's scalar (what multiplies −F x_ab) comes first, then the rates.
  [[gnu::always_inline]] PairLane pieces(const Centre& a, std::int64_t b, bool valid) const {
    PairLane l;
    l.dx0 = a.x0 - x0[b], l.dx1 = a.x1 - x1[b], l.dx2 = z ? a.x2 - x2[b] : 0.0;
    // In 2D no "+ 0.0": the compiler may not drop it (it would turn −0 into +0).
    l.r2 = z ? l.dx0 * l.dx0 + l.dx1 * l.dx1 + l.dx2 * l.dx2 : l.dx0 * l.dx0 + l.dx1 * l.dx1;
    l.r = std::sqrt(l.r2);
    l.inside = valid & (l.r2 < cut2);
    // ∇_a W_ab = F x_ab. Computed for every lane and then selected, so that the kernel's
    // constants are not loads under a mask (which keeps GCC from vectorising).
    const double gradFactor = kernel.gradFactorInside(l.r);
    l.F = l.inside ? gradFactor : 0.0;
    if constexpr (needVelocity) {
      l.dv0 = a.v0 - v0[b], l.dv1 = a.v1 - v1[b];
      if constexpr (z) l.dv2 = a.v2 - v2[b];
      l.vr = z ? l.dv0 * l.dx0 + l.dv1 * l.dx1 + l.dv2 * l.dx2 : l.dv0 * l.dx0 + l.dv1 * l.dx1;
    }
    // The gradient's direction: x_ab unless GradientCorrectionTerm corrects it.
    l.g0 = l.dx0, l.g1 = l.dx1, l.g2 = l.dx2, l.vg = l.vr;
    if constexpr (corrected) {
      l.Lxx = a.L.Lxx + L_.Lxx[b], l.Lyy = a.L.Lyy + L_.Lyy[b], l.Lxy = a.L.Lxy + L_.Lxy[b];
      if constexpr (z) {
        l.Lzz = a.L.Lzz + L_.Lzz[b], l.Lxz = a.L.Lxz + L_.Lxz[b], l.Lyz = a.L.Lyz + L_.Lyz[b];
      }
    }
    l.rhoA = a.rho, l.rhoB = rho[b], l.prA = a.pr, l.prB = pr[b];
    if constexpr (tensileR) l.RA = a.R, l.RB = R[b];
    if constexpr (soundSpeed) l.cA = a.c, l.cB = c[b];
    if constexpr (internalEnergy) l.eA = a.e, l.eB = e[b];
    l.mA = a.mass, l.mB = mass[b];
    if constexpr (generic) {
      l.scalar = std::get<0>(terms_).weight * (l.prA + l.prB);
    } else {
      l.scalar = pressure ? l.prA + l.prB : 0.0;
    }
    std::apply([&](const auto&... term) { (term.scalar(l, kernel), ...); }, terms_);
    if constexpr (momentum) {
      const double p = l.scalar * l.F;
      l.s0 = -p * l.g0, l.s1 = -p * l.g1;
      if constexpr (z) l.s2 = -p * l.g2;
    }
    std::apply([&](const auto&... term) { (term.rates(l, kernel), ...); }, terms_);
    return l;
  }

  // What the pair (a, b) adds to a's sums.
  [[gnu::always_inline]] Sums pair(const Centre& a, std::int64_t b, bool valid) const {
    const PairLane p = pieces(a, b, valid);
    const double mb = mass[b];
    Sums out;
    if constexpr (momentum) {
      out.f0 = mb * p.s0, out.f1 = mb * p.s1;
      if constexpr (z) out.f2 = mb * p.s2;
    }
    if constexpr (byMass) out.drho += mb * p.densityByMass;
    if constexpr (byVolume) out.drho += p.densityByVolume * volume[b];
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

  // to[at] = from[k] (Set) or += for each field this loop sums: a tile's reactions into the
  // sums or into an export slot, and an export slot into the sums.
  template <bool Set = false>
  [[gnu::always_inline]] static void addFields(const Reactions& to, std::int64_t at,
                                               const Reactions& from, std::int64_t k) {
    const auto put = [](double& into, double value) {
      if constexpr (Set) {
        into = value;
      } else {
        into += value;
      }
    };
    if constexpr (momentum) {
      put(to.f0[at], from.f0[k]), put(to.f1[at], from.f1[k]);
      if constexpr (z) put(to.f2[at], from.f2[k]);
    }
    if constexpr (density) put(to.drho[at], from.drho[k]);
    if constexpr (energy) put(to.de[at], from.de[k]);
  }

  // A tile of the cluster-pair traversal (ClusterPairs): the centres of one i-cluster, at sorted
  // positions iStart + i for the bits i of `reach` (those within reach of the j-cluster), against
  // the kTile entries of a j-cluster's window starting at `window`, of which lanes lo .. hi - 1
  // are the j-cluster. The j values are loaded as whole vectors and every lane is a pair (masked
  // beyond 2h, outside the cluster, and with Newton's third law where b <= a), so no lane is left
  // to a scalar remainder. The centres' sums stay in one vector of lanes per field (ClusterSums),
  // reduced once per i-cluster; with Newton the j reactions are summed over the centres in
  // registers and added to `out` once per tile.
  struct ClusterSums {
    double f0[kTile][kTile], f1[kTile][kTile], f2[kTile][kTile], drho[kTile][kTile],
        de[kTile][kTile];
  };
  // `exported`: the j reactions go to an export slot, lane k to entry k of `out`, all lanes (the
  // import takes the cluster's own), rather than to the sorted positions of the cluster's lanes;
  // `first`: the slot's first tile, which sets it rather than adds to it.
  template <bool Newton>
  [[gnu::always_inline]] void tile(const Centre* centres, std::int64_t iStart, unsigned reach,
                                   std::int64_t window, std::int64_t lo, std::int64_t hi,
                                   ClusterSums& acc, const Reactions& out, bool exported = false,
                                   bool first = false) const {
    double r0[kTile] = {}, r1[kTile] = {}, r2[kTile] = {}, rRho[kTile] = {}, rE[kTile] = {};
    for (unsigned m = reach; m != 0; m &= m - 1) {
      const int i = std::countr_zero(m);
      const Centre& ca = centres[i];
      const std::int64_t a = iStart + i;
      double *const s0 = acc.f0[i], *const s1 = acc.f1[i], *const s2 = acc.f2[i],
                    *const sRho = acc.drho[i], *const sE = acc.de[i];
#pragma omp simd simdlen(kTile)
      for (std::int64_t k = 0; k < kTile; ++k) {
        const std::int64_t b = window + k;
        const bool valid = (k >= lo) & (k < hi) & (!Newton | (b > a));
        const PairLane p = pieces(ca, b, valid);
        // m_b on a's side and m_a on b's, or 1 where the store applies the one mass.
        const double mb = OneMass ? 1.0 : mass[b], ma = OneMass ? 1.0 : ca.mass;
        const double mbRho = massFreeDensity ? 1.0 : mass[b];
        const double maRho = massFreeDensity ? 1.0 : ca.mass;
        if constexpr (momentum) {
          s0[k] += mb * p.s0, s1[k] += mb * p.s1;
          if constexpr (z) s2[k] += mb * p.s2;
        }
        // Each piece straight into its sum: one multiply-add (the loop is bound by its
        // multiplications).
        if constexpr (byMass) sRho[k] += mbRho * p.densityByMass;
        if constexpr (byVolume) sRho[k] += p.densityByVolume * volume[b];
        if constexpr (energy) sE[k] += mb * p.energyA;
        if constexpr (Newton) {
          if constexpr (momentum) {
            r0[k] -= ma * p.s0, r1[k] -= ma * p.s1;
            if constexpr (z) r2[k] -= ma * p.s2;
          }
          if constexpr (byMass) rRho[k] += maRho * p.densityByMass;
          if constexpr (byVolume) rRho[k] -= p.densityByVolume * ca.volume;
          if constexpr (energy) rE[k] += ma * p.energyB;
        }
      }
    }
    if constexpr (Newton) {
      // Only the cluster's own lanes: the others may belong to a chunk another thread sums.
      // A full cluster, nearly every one, as one vector per field (a loop from lo to hi is
      // compiled with remainders).
      const Reactions r{r0, r1, r2, rRho, rE};
      const std::int64_t offset = exported ? 0 : window;
      if (first) {
#pragma omp simd simdlen(kTile)
        for (std::int64_t k = 0; k < kTile; ++k) addFields<true>(out, k, r, k);
      } else if (exported || (lo == 0 && hi == kTile)) {
#pragma omp simd simdlen(kTile)
        for (std::int64_t k = 0; k < kTile; ++k) addFields(out, offset + k, r, k);
      } else {
        for (std::int64_t k = lo; k < hi; ++k) addFields(out, offset + k, r, k);
      }
    }
  }

  // All tiles of i-cluster c; adds its centres' sums to `out`, and the reactions of its pairs
  // with later chunks to their export slots in `exports`. `entries` is how many entries the
  // arrays hold (at least kTile): a j-cluster at the very end is read through a window shifted
  // back so that it ends there (ClusterPairs::window).
  void sumCluster(const ClusterPairs& pairs, const ClusterPairs::Chunk& chunk, std::uint32_t c,
                  std::int64_t entries, const Reactions& out, double* exports) const {
    const std::int64_t iStart = pairs.clusterStart(c);
    const int iLength = static_cast<int>(pairs.clusterStart(c + 1) - iStart);
    Centre centres[kTile];
    for (int i = 0; i < iLength; ++i) fillCentre(centres[i], iStart + i);
    ClusterSums acc;
    for (int i = 0; i < iLength; ++i) {
      for (int k = 0; k < kTile; ++k) {
        if constexpr (momentum) {
          acc.f0[i][k] = 0.0, acc.f1[i][k] = 0.0;
          if constexpr (z) acc.f2[i][k] = 0.0;
        }
        if constexpr (density) acc.drho[i][k] = 0.0;
        if constexpr (energy) acc.de[i][k] = 0.0;
      }
    }
    // One call of each tile form, so that both are inlined: the chunk's own tiles and those
    // exported to later chunks take the Newton form.
    const std::uint32_t newtonEnd = pairs.newtonEnd(c);
    const std::uint32_t tileEnd = pairs.tileEnd(c);
    for (std::uint32_t t = pairs.tileBegin(c); t < tileEnd; ++t) {
      if (prefetchedFields_ > 0 && t + kAhead < chunk.tiles.size()) {
        const std::int64_t ahead = pairs.window(chunk.tiles[t + kAhead], entries).first;
        // A window of kTile entries spans two cache lines unless it is aligned.
        for (int k = 0; k < prefetchedFields_; ++k) {
          __builtin_prefetch(prefetched_[k] + ahead);
          __builtin_prefetch(prefetched_[k] + ahead + kTile - 1);
        }
      }
      const bool own = t < newtonEnd;
      const std::uint32_t how = own ? ClusterPairs::kOwnShare : chunk.exportSlot[t];
      if (how == ClusterPairs::kFromOtherSide) continue;
      const ClusterPairs::Window w = pairs.window(chunk.tiles[t], entries);
      if (own || how != ClusterPairs::kOwnShare) {
        const std::uint32_t slot = chunk.firstSlot + (how & ~ClusterPairs::kFirstOfSlot);
        tile<true>(centres, iStart, chunk.reach[t], w.first, w.lo, w.hi, acc,
                   own ? out : slotReactions(exports, slot), !own,
                   !own && (how & ClusterPairs::kFirstOfSlot));
      } else {
        tile<false>(centres, iStart, chunk.reach[t], w.first, w.lo, w.hi, acc, out);
      }
    }
    for (int i = 0; i < iLength; ++i) {
      const std::int64_t a = iStart + i;
      double f0 = 0.0, f1 = 0.0, f2 = 0.0, drho = 0.0, de = 0.0;
      for (int k = 0; k < kTile; ++k) {
        if constexpr (momentum) {
          f0 += acc.f0[i][k], f1 += acc.f1[i][k];
          if constexpr (z) f2 += acc.f2[i][k];
        }
        if constexpr (density) drho += acc.drho[i][k];
        if constexpr (energy) de += acc.de[i][k];
      }
      if constexpr (momentum) {
        out.f0[a] += f0, out.f1[a] += f1;
        if constexpr (z) out.f2[a] += f2;
      }
      if constexpr (density) out.drho[a] += drho;
      if constexpr (energy) out.de[a] += de;
    }
  }

  // The pair's virial x_ab·f_ab, f_ab = m_a m_b s the force on a from b.
  [[gnu::always_inline]] double virial(const Centre& a, std::int64_t b, bool valid) const {
    const PairLane p = pieces(a, b, valid);
    return a.mass * mass[b] * (p.dx0 * p.s0 + p.dx1 * p.s1 + (z ? p.dx2 * p.s2 : 0.0));
  }

  // Half the virial of each pair of the tiles of i-cluster c, for each of its particles that
  // `half` marks (0.5 owned, 0 ghost), and with Newton's third law for each j particle too.
  double clusterVirial(const ClusterPairs& pairs, const ClusterPairs::Chunk& chunk, std::uint32_t c,
                       std::int64_t entries, const double* half) const {
    const std::int64_t iStart = pairs.clusterStart(c);
    double sum = 0.0;
    for (std::uint32_t t = pairs.tileBegin(c); t < pairs.tileEnd(c); ++t) {
      const bool newton = t < pairs.newtonEnd(c);
      const ClusterPairs::Window w = pairs.window(chunk.tiles[t], entries);
      const std::int64_t window = w.first, lo = w.lo, hi = w.hi;
      for (unsigned m = chunk.reach[t]; m != 0; m &= m - 1) {
        const std::int64_t a = iStart + std::countr_zero(m);
        const Centre ca = centre(a);
        const double halfA = half[a];
#pragma omp simd simdlen(kTile) reduction(+ : sum)
        for (std::int64_t k = 0; k < kTile; ++k) {
          const std::int64_t b = window + k;
          const bool valid = (k >= lo) & (k < hi) & (!newton | (b > a));
          sum += (halfA + (newton ? half[b] : 0.0)) * virial(ca, b, valid);
        }
      }
    }
    return sum;
  }

  // Writes the sums of the owned particles among sorted positions s0 .. s1 - 1 (`order` maps
  // a sorted position to its particle; in place, the sums are f/m, dρ/dt, de/dt of P itself).
  void storeSorted(Particles& P, const std::uint32_t* order, std::int64_t s0, std::int64_t s1,
                   const Reactions& s) const {
    const size_t owned = P.owned();
    // Through the components' pointers: a Vec3 through the field's accessor goes by the
    // stack and a test of the dimension per particle.
    const auto f = P.f.pointers();
    double *const f0 = f[0], *const f1 = f[1], *const f2 = f[2];
    double *const drho = P.drho.data(), *const de = P.de.data();
    for (std::int64_t a = s0; a < s1; ++a) {
      const size_t i = order[a];
      if (i >= owned) continue;
      // f = m_a Σ m_b s, with one mass m_a² Σ s; with one mass the rates' sums lack m_b = m_a.
      const double fScale = OneMass ? mass[a] * mass[a] : mass[a];
      if constexpr (momentum) {
        f0[i] = fScale * s.f0[a], f1[i] = fScale * s.f1[a];
        if constexpr (z) f2[i] = fScale * s.f2[a];
      } else {
        f0[i] = 0.0, f1[i] = 0.0;
        if constexpr (z) f2[i] = 0.0;
      }
      if constexpr (density) {
        if (storeDensity) drho[i] = massFreeDensity ? mass[a] * s.drho[a] : s.drho[a];
      }
      if constexpr (energy) {
        if (storeEnergy) de[i] = OneMass ? mass[a] * s.de[a] : s.de[a];
      }
    }
  }

  // Writes the sums of owned particle i, whose arrays entry is a.
  void store(Particles& P, size_t i, std::int64_t a, const Sums& s) const {
    P.f[i] = mass[a] * Vec3(s.f0, s.f1, s.f2);
    if constexpr (density) {
      if (storeDensity) P.drho[i] = s.drho;
    }
    if constexpr (energy) {
      if (storeEnergy) P.de[i] = s.de;
    }
  }

 private:
  // Each term's evaluator from the scene; in the generic loop every term, on or off.
  using Evaluators = PairTermTypes::Evaluators<kBits>;
  template <size_t... K>
  static Evaluators evaluators(const LoopData& d, std::index_sequence<K...>) {
    return Evaluators{std::tuple_element_t<K, Evaluators>(d.source, (d.terms >> K) & 1u)...};
  }

  Kernel kernel;
  double cut2;
  bool storeDensity, storeEnergy;  // the scene's terms give dρ/dt, de/dt
  const double *x0, *x1, *x2, *v0, *v1, *v2, *rho, *mass, *pr, *R, *c, *volume, *e;
  [[no_unique_address]] CorrectionView L_;  // ½ L (PairArrays::halfL)
  Evaluators terms_;
  // The j arrays the tiles read, where they are prefetched (none: not prefetched).
  static constexpr size_t kPrefetchedMax = 11;
  const double* prefetched_[kPrefetchedMax] = {};
  int prefetchedFields_ = 0;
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

// Over cluster pairs (ClusterPairs): each chunk by one thread, in sorted order, with Newton's
// third law, its pairs with later chunks' reactions into its export slots; after one barrier
// each chunk adds the slots of earlier chunks for its clusters, in slot order, and stores its
// sums. So the result does not depend on the thread count. Ghosts take part as j particles (and
// as i particles only for the shares of owned partners); their own sums are never stored.
template <typename Kernel, unsigned Terms, bool OneMass>
void clusterLoop(const LoopData& d) {
  const PairTerms<Kernel, Terms, OneMass> terms(d);
  const ClusterPairs& pairs = d.ranges->clusters();
  const Reactions out = d.reactions;
  const std::uint32_t* order = d.ranges->order().data();
  const std::int64_t entries = d.A.view.entries;
  using Evaluator = PairTerms<Kernel, Terms, OneMass>;
  constexpr bool z = Evaluator::z;
  constexpr bool density = Evaluator::density;
  constexpr bool energy = Evaluator::energy;
#pragma omp parallel firstprivate(terms)
  {
    const ClusterPairs::ChunkRange share =
        pairs.threadChunks(omp_get_thread_num(), omp_get_num_threads());
    for (std::int64_t k = share.begin; k < share.end; ++k) {
      const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(k)];
      const std::int64_t s0 = pairs.clusterStart(chunk.firstCluster);
      const std::int64_t s1 = pairs.clusterStart(chunk.endCluster);
      for (std::int64_t a = s0; a < s1; ++a) {
        if constexpr (Evaluator::momentum) {
          out.f0[a] = 0.0, out.f1[a] = 0.0;
          if constexpr (z) out.f2[a] = 0.0;
        }
        if constexpr (density) out.drho[a] = 0.0;
        if constexpr (energy) out.de[a] = 0.0;
      }
      for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
        terms.sumCluster(pairs, chunk, c, entries, out, d.exports);
      }
    }
#pragma omp barrier
    for (std::int64_t k = share.begin; k < share.end; ++k) {
      const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(k)];
      for (std::uint32_t slot : chunk.imports) {
        const Reactions in = Evaluator::slotReactions(d.exports, slot);
        const ClusterPairs::Window w = pairs.window(pairs.slotCluster(slot), entries);
        // A full cluster as one vector per field, as in the tiles.
        if (w.lo == 0 && w.hi == Evaluator::kTile) {
#pragma omp simd simdlen(Evaluator::kTile)
          for (std::int64_t lane = 0; lane < Evaluator::kTile; ++lane) {
            Evaluator::addFields(out, w.first + lane, in, lane);
          }
        } else {
          for (std::int64_t lane = w.lo; lane < w.hi; ++lane) {
            Evaluator::addFields(out, w.first + lane, in, lane);
          }
        }
      }
      terms.storeSorted(d.P, order, pairs.clusterStart(chunk.firstCluster),
                        pairs.clusterStart(chunk.endCluster), out);
    }
  }
}

// Σ_pairs x_ab·f_ab of the pair forces (the virial of LAMMPS's compute pressure), with the
// generic loop's terms, so that no combination needs a second loop of its own. Each owned
// particle adds half of each of its pairs: a pair across a periodic face or between two ranks,
// which each side meets with the other's image, then counts once.
template <typename Kernel>
double listVirial(const LoopData& d, const double*) {
  const PairTerms<Kernel, kGeneric> terms(d);
  const NeighborList& list = *d.list;
  const std::int64_t n = static_cast<std::int64_t>(d.P.owned());
  double sum = 0.0;
#pragma omp parallel for schedule(dynamic, 256) firstprivate(terms) reduction(+ : sum)
  for (std::int64_t a = 0; a < n; ++a) {
    const std::uint32_t* neighbor = list.begin(a);
    const std::int64_t count = list.end(a) - neighbor;
    const auto ca = terms.centre(a);
    double own = 0.0;
#pragma omp simd reduction(+ : own)
    for (std::int64_t k = 0; k < count; ++k) own += terms.virial(ca, neighbor[k], true);
    sum += 0.5 * own;
  }
  return sum;
}

// `half`: 0.5 at the sorted positions of owned particles, 0 at ghosts and padding.
template <typename Kernel>
double clusterVirial(const LoopData& d, const double* half) {
  const PairTerms<Kernel, kGeneric> terms(d);
  const ClusterPairs& pairs = d.ranges->clusters();
  const std::int64_t entries = d.A.view.entries;
  const std::int64_t chunks = static_cast<std::int64_t>(pairs.chunks().size());
  double sum = 0.0;
#pragma omp parallel for schedule(dynamic, 1) firstprivate(terms) reduction(+ : sum)
  for (std::int64_t k = 0; k < chunks; ++k) {
    const ClusterPairs::Chunk& chunk = pairs.chunks()[static_cast<size_t>(k)];
    for (std::uint32_t c = chunk.firstCluster; c < chunk.endCluster; ++c) {
      sum += terms.clusterVirial(pairs, chunk, c, entries, half);
    }
  }
  return sum;
}

template <typename Kernel>
VirialFunction selectVirial(Traversal traversal) {
  return traversal == Traversal::Clusters ? &clusterVirial<Kernel> : &listVirial<Kernel>;
}

template <typename Kernel, Traversal T>
constexpr LoopFunction loopOf(unsigned terms, bool oneMass) {
  constexpr auto one = []<unsigned Terms, bool OneMass>() -> LoopFunction {
    if constexpr (T == Traversal::Clusters) {
      return &clusterLoop<Kernel, Terms, OneMass>;
    } else {
      return &listLoop<Kernel, Terms>;
    }
  };
  LoopFunction found = one.template operator()<kGeneric, false>();
  // The index list has the generic loop only (force_loop.cpp).
  if constexpr (T == Traversal::List) return found;
  // Only the combinations listed for this kernel's family are instantiated.
  [&]<size_t... I>(std::index_sequence<I...>) {
    (
        [&] {
          if constexpr (kCompiledTerms[I].kernels == kFamily<Kernel>) {
            constexpr CompiledCombination listed = kCompiledTerms[I];
            if (terms == listed.terms) {
              if (oneMass) {
                found = one.template operator()<listed.terms, true>();
              } else if constexpr (listed.masses == MassForms::OneAndSeveral) {
                found = one.template operator()<listed.terms, false>();
              }
            }
          }
        }(),
        ...);
  }
  (std::make_index_sequence<std::size(kCompiledTerms)>{});
  return found;
}

template <typename Kernel>
LoopFunction selectLoop(Traversal traversal, unsigned terms, bool oneMass) {
  return traversal == Traversal::Clusters ? loopOf<Kernel, Traversal::Clusters>(terms, oneMass)
                                          : loopOf<Kernel, Traversal::List>(terms, oneMass);
}

}  // namespace sph::pair_loop
