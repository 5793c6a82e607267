// Every compiled combination of pair terms, and the generic loop, against the pair formulas by
// hand and against each other, for both kernels in 2D and 3D and over both traversals.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "gradient_correction_by_hand.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/random_patch.h"
#include "sph/force_loop.h"
#include "sph/kernels.h"
#include "sph/pair_loop.h"

using namespace sph;
using namespace sph::pair_loop;

namespace {
constexpr double kH = 0.0013, kDeltaP = 0.0008, kEta2 = 1.69e-8, kNu = 1e-6, kDelta = 0.1,
                 kD = 2e-4;
constexpr double kSentinel = 7.0;  // dρ/dt and de/dt before the loop: kept where a term is off
constexpr unsigned kArtVisc = termBits<ArtificialViscosityTerm>,
                   kTensCorr = termBits<TensileCorrectionTerm>,
                   kLaminar = termBits<LaminarViscosityTerm>,
                   kContinuity = termBits<ContinuityTerm>, kEnergy = termBits<EnergyTerm>,
                   kDiffusion = termBits<DensityDiffusionTerm>,
                   kHeat = termBits<HeatConductionTerm>,
                   kHydrostatic = termBits<HydrostaticDiffusionTerm>,
                   kCorrection = termBits<GradientCorrectionTerm>;
const Vec3 kGravity(0.3, -9.81, 0.7);  // z is dropped in 2D

// The scene's settings for a combination of Term bits.
void configure(unsigned terms, KernelKind kernel, PairSphParams& pair, PhysicsConfig& config) {
  pair = PairSphParams{};
  pair.kernel = kernel;
  pair.h = kH;
  if (terms & kArtVisc) pair.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, kEta2};
  if (terms & kTensCorr) pair.tensCorr = TensileCorrection{0.2, std::nullopt};
  if (terms & kLaminar) pair.laminarVisc = LaminarViscosity{kNu};
  // LAMMPS's form, which reads the masses too.
  if (terms & kHeat) pair.heatConduction = HeatConduction{kD, true};
  if (terms & kCorrection) pair.gradientCorrection = GradientCorrection{};
  config = PhysicsConfig{};
  config.continuity = terms & kContinuity;
  config.energy = terms & kEnergy;
  if (terms & (kDiffusion | kHydrostatic)) config.diffusionDelta = kDelta;
  config.diffusionHydrostatic = terms & kHydrostatic;
  config.gravity = kGravity;
  config.gravityFixes = 1;
}

// Two particles within 2h, approaching, b with a negative pressure (tensCorr acts on it).
Particles twoParticles(int dimension) {
  Particles P;
  P.addOwned(1, 1, Vec3(0.0, 0.0, 0.0), 1.0e-3, 1010.0);
  P.addOwned(2, 1, Vec3(0.0009, 0.0004, dimension == 3 ? 0.0003 : 0.0), 1.5e-3, 990.0);
  P.v[0] = Vec3(0.3, 0.1, dimension == 3 ? -0.05 : 0.0);
  P.v[1] = Vec3(-0.2, 0.05, dimension == 3 ? 0.02 : 0.0);
  P.p[0] = 250.0, P.p[1] = -120.0;
  P.soundSpeed[0] = 20.0, P.soundSpeed[1] = 22.0;
  P.e[0] = 3.0, P.e[1] = 1.25;
  for (size_t i = 0; i < 2; ++i) P.drho[i] = P.de[i] = kSentinel;
  return P;
}

struct Expected {
  Vec3 f;
  double drho, de;
};

// Particle a = 0's f, dρ/dt and de/dt by hand (Monaghan 1992, 2000; Morris et al. 1997;
// Molteni & Colagrossi 2009; LAMMPS's sph/heatconduction), for the terms that are on. Two
// particles have too few neighbours for the kernel gradient correction (M_a has rank 1): it
// leaves them uncorrected (the patch below checks it corrected).
Expected byHand(const Particles& P, unsigned terms, KernelKind kernel, int dimension) {
  const Vec3 xab = P.x[0] - P.x[1], vab = P.v[0] - P.v[1];
  const double r2 = xab.squaredNorm(), r = std::sqrt(r2);
  const double F =
      withKernel(kernel, dimension, kH, [&](const auto& k) { return k.gradFactor(r); });
  const double f =
      withKernel(kernel, dimension, kH, [&](const auto& k) { return k.W(r) / k.W(kDeltaP); });
  const double ra = P.rho[0], rb = P.rho[1], ma = P.mass[0], mb = P.mass[1];
  const double vr = vab.dot(xab);
  const double mu = kH * vr / (r2 + kEta2);
  const double Pi = terms & kArtVisc ? (-0.1 * 25.0 * mu + 0.2 * mu * mu) / (0.5 * (ra + rb)) : 0.0;
  const double pressure = P.p[0] / (ra * ra) + P.p[1] / (rb * rb);
  const double Rab = terms & kTensCorr ? 0.2 * 120.0 / (rb * rb) * std::pow(f, 4) : 0.0;
  Vec3 acceleration = -mb * (pressure + Pi + Rab) * F * xab;
  if (terms & kLaminar) {
    acceleration += mb * kNu * (ra + rb) / (ra * rb) * F * r2 / (r2 + 0.01 * kH * kH) * vab;
  }
  double drho = (terms & kContinuity) ? mb * F * vr : 0.0;
  if (terms & kDiffusion) drho += 2 * kDelta * kH * 21.0 * (ra - rb) * F * mb / rb;
  if (terms & kHydrostatic) {
    // Fourtakas et al. (2019): less the column's rho_a - rho_b, rhobar g.x_ab / cbar^2.
    const double cbar = 0.5 * (20.0 + 22.0), rhobar = 0.5 * (ra + rb);
    drho -= 2 * kDelta * kH * 21.0 * rhobar * kGravity.dot(xab) / (cbar * cbar) * F * mb / rb;
  }
  if (!(terms & (kContinuity | kDiffusion | kHydrostatic))) drho = kSentinel;
  double de = terms & kEnergy ? mb * (P.p[0] / (ra * ra) + 0.5 * Pi) * F * vr : 0.0;
  if (terms & kHeat) {
    // LAMMPS: desph_a = 2 m_a m_b/(m_a + m_b) (rho_a + rho_b)/(rho_a rho_b) D (E_a - E_b) wfd.
    const double dE =
        2 * ma * mb / (ma + mb) * (ra + rb) / (ra * rb) * kD * (ma * P.e[0] - mb * P.e[1]) * F;
    de += dE / ma;
  }
  if (!(terms & (kEnergy | kHeat))) de = kSentinel;
  return {ma * acceleration, drho, de};
}

// The combinations to check: every compiled one and some that take the generic loop.
std::vector<unsigned> combinations() {
  std::vector<unsigned> all;
  for (const CompiledCombination& listed : kCompiledTerms) all.push_back(listed.terms);
  for (unsigned terms :
       {kAllTerms, kAllTerms - kEnergy, kArtVisc | kTensCorr, kLaminar | kEnergy | kDiffusion,
        kArtVisc | kEnergy | kHeat, kArtVisc | kContinuity | kEnergy | kCorrection}) {
    for (KernelKind kernel :
         {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
          KernelKind::CubicSpline, KernelKind::Lucy}) {
      REQUIRE(!isCompiled(kernel, terms, true));
    }
    all.push_back(terms);
  }
  return all;
}

enum class Over { List, Clusters, ClustersOneMass };

void compute(Particles& P, Over over, const PairSphParams& pair, const PhysicsConfig& config,
             int dimension, PairLoopPath path) {
  const double cutoff = 2.2 * kH;
  PairArrays arrays;
  if (over == Over::List) {
    NeighborList list;
    list.build(P, dimension, cutoff, {}, 0);
    computePairForces(P, list, pair, config, dimension, kDeltaP, arrays, path);
  } else {
    NeighborRanges ranges;
    ranges.build(P, dimension, cutoff);
    computePairForces(P, ranges, pair, config, dimension, kDeltaP, arrays, path);
  }
}
}  // namespace

TEST_CASE("every compiled combination of terms, and the generic loop, gives the pair formulas",
          "[physics][pair]") {
  for (int dimension : {2, 3}) {
    for (KernelKind kernel :
         {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
          KernelKind::CubicSpline, KernelKind::Lucy}) {
      for (unsigned terms : combinations()) {
        // The pair's two masses, or one mass for both and the loops' one-mass form.
        for (bool oneMass : {false, true}) {
          for (Over over : {Over::List, Over::Clusters}) {
            for (PairLoopPath path : {PairLoopPath::Compiled, PairLoopPath::Generic}) {
              INFO(dimension << "D, kernel " << static_cast<int>(kernel) << ", terms " << terms
                             << (over == Over::List ? ", index list" : ", cluster pairs")
                             << (path == PairLoopPath::Generic ? ", generic" : "")
                             << (oneMass ? ", one mass" : ""));
              PairSphParams pair;
              PhysicsConfig config;
              configure(terms, kernel, pair, config);
              Particles P = twoParticles(dimension);
              if (oneMass) {
                REQUIRE(P.mass[1] != P.mass[0]);
                P.mass[1] = P.mass[0];
                config.oneMass = true;
              }
              const Expected expected = byHand(P, terms, kernel, dimension);
              compute(P, over, pair, config, dimension, path);
              CHECK((P.f[0] - expected.f).norm() < 1e-12 * expected.f.norm());
              CHECK(P.drho[0] == Approx(expected.drho).epsilon(1e-12));
              CHECK(P.de[0] == Approx(expected.de).epsilon(1e-12));
              // Newton's third law: the forces on a and b cancel.
              CHECK((P.f[0].vec() + P.f[1].vec()).norm() < 1e-15 * P.f[0].vec().norm());
            }
          }
        }
      }
    }
  }
}

TEST_CASE("each compiled loop equals the generic loop on a patch of particles", "[physics][pair]") {
  for (int dimension : {2, 3}) {
    // A jittered lattice, sorted as a run sorts it, so that the cluster traversal sums in
    // place; smaller under AddressSanitizer, where the instrumented loops take 20 s at full
    // size (the same paths either way).
#ifdef __SANITIZE_ADDRESS__
    const int perSide = dimension == 2 ? 24 : 8;
#else
    const int perSide = dimension == 2 ? 40 : 12;
#endif
    Particles patch = test::randomPatch(dimension, perSide, kH / 1.3, 3);
    for (size_t a = 0; a < patch.owned(); ++a) {
      patch.drho[a] = patch.de[a] = kSentinel;
      patch.e[a] = 1.0 + 0.5 * std::sin(3.0 * static_cast<double>(a));
    }
    NeighborRanges sort;
    sort.build(patch, dimension, 2.2 * kH);
    patch.permuteOwned(sort.order());
    sort.build(patch, dimension, 2.2 * kH);
    REQUIRE(sort.identityOrder());
    Particles oneMassPatch = patch;
    std::fill(oneMassPatch.mass.begin(), oneMassPatch.mass.end(), patch.mass[0]);
    for (KernelKind kernel :
         {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
          KernelKind::CubicSpline, KernelKind::Lucy}) {
      for (unsigned terms : combinations()) {
        // The patch's masses, and one mass for all with the loops' one-mass form over
        // cluster pairs (the index list has the generic loop only).
        for (Over over : {Over::List, Over::Clusters, Over::ClustersOneMass}) {
          INFO(dimension << "D, kernel " << static_cast<int>(kernel) << ", terms " << terms
                         << (over == Over::List ? ", index list" : ", cluster pairs")
                         << (over == Over::ClustersOneMass ? ", one mass" : ""));
          PairSphParams pair;
          PhysicsConfig config;
          configure(terms, kernel, pair, config);
          Particles compiled = over == Over::ClustersOneMass ? oneMassPatch : patch;
          Particles generic = compiled;
          config.oneMass = over == Over::ClustersOneMass;
          compute(compiled, over, pair, config, dimension, PairLoopPath::Compiled);
          compute(generic, over, pair, config, dimension, PairLoopPath::Generic);
          // Each field to round-off of its largest value: a particle's dρ/dt may be the
          // near-cancelling sum of continuity and diffusion.
          double scale = 0.0, rhoScale = 0.0, eScale = 0.0;
          for (size_t i = 0; i < patch.owned(); ++i) {
            scale = std::max(scale, compiled.f[i].norm());
            rhoScale = std::max(rhoScale, std::abs(compiled.drho[i]));
            eScale = std::max(eScale, std::abs(compiled.de[i]));
          }
          REQUIRE(scale > 0.0);
          double worst = 0.0, worstRho = 0.0, worstE = 0.0;
          for (size_t i = 0; i < patch.owned(); ++i) {
            worst = std::max(worst, (compiled.f[i] - generic.f[i]).norm() / scale);
            worstRho = std::max(worstRho, std::abs(compiled.drho[i] - generic.drho[i]) / rhoScale);
            worstE = std::max(worstE, std::abs(compiled.de[i] - generic.de[i]) / eScale);
          }
          CHECK(worst < 1e-13);
          CHECK(worstRho < 1e-13);
          CHECK(worstE < 1e-13);
          // A rate the scene's terms do not give is left as it was, on either path.
          if (!(terms & (kContinuity | kDiffusion | kHydrostatic)))
            CHECK(generic.drho[0] == kSentinel);
          if (!(terms & (kEnergy | kHeat))) CHECK(generic.de[0] == kSentinel);
        }
      }
    }
  }
}

namespace {
// Every owned particle's f, dρ/dt and de/dt on a patch by hand, summed over all pairs, with the
// kernel gradient correction (Bonet & Lok 1999): ∇_a W_ab = F ½(L_a + L_b) x_ab in the pressure
// and artificial viscosity force, continuity and the energy's work; the density diffusion
// and its hydrostatic part with the plain F (for the terms of `terms` among those).
std::vector<Expected> patchByHand(const Particles& P, unsigned terms, KernelKind kernel,
                                  int dimension) {
  const std::vector<Eigen::Matrix3d> L = test::correctionsByHand(P, kernel, dimension, kH);
  std::vector<Expected> out(P.owned());
  Vec3 g = kGravity;
  if (dimension == 2) g.z() = 0.0;
  withKernel(kernel, dimension, kH, [&](const auto& k) {
    for (size_t a = 0; a < P.owned(); ++a) {
      Vec3 acceleration = Vec3::Zero();
      double drho = 0.0, de = 0.0;
      const double ra = P.rho[a];
      for (size_t b = 0; b < P.size(); ++b) {
        if (b == a) continue;
        const Vec3 xab = P.x[a] - P.x[b], vab = P.v[a] - P.v[b];
        const double r2 = xab.squaredNorm(), F = k.gradFactor(std::sqrt(r2));
        if (F == 0.0) continue;
        const Vec3 gab = 0.5 * (L[a] + L[b]) * xab;
        const double rb = P.rho[b], mb = P.mass[b], vr = vab.dot(xab), vg = vab.dot(gab);
        const double mu = kH * vr / (r2 + kEta2);
        const double Pi = (terms & kArtVisc) && vr < 0.0
                              ? (-0.1 * 25.0 * mu + 0.2 * mu * mu) / (0.5 * (ra + rb))
                              : 0.0;
        const double pa = P.p[a] / (ra * ra), pb = P.p[b] / (rb * rb);
        acceleration -= mb * (pa + pb + Pi) * F * gab;
        if (terms & kContinuity) drho += mb * F * vg;
        const double cSum = P.soundSpeed[a] + P.soundSpeed[b];
        if (terms & kDiffusion) drho += kDelta * kH * cSum * (ra - rb) * F * mb / rb;
        if (terms & kHydrostatic) {
          const double cbar = 0.5 * cSum, rhobar = 0.5 * (ra + rb);
          drho -= kDelta * kH * cSum * rhobar * g.dot(xab) / (cbar * cbar) * F * mb / rb;
        }
        if (terms & kEnergy) de += mb * (pa + 0.5 * Pi) * F * vg;
      }
      out[a] = {P.mass[a] * acceleration, drho, de};
    }
  });
  return out;
}
}  // namespace

TEST_CASE("the kernel gradient correction's loops give the corrected pair formulas on a patch",
          "[physics][pair][gradientCorrection]") {
  const unsigned tank = kArtVisc | kContinuity | kDiffusion | kHydrostatic | kCorrection;
  const unsigned energy = kArtVisc | kContinuity | kEnergy | kCorrection;
  for (KernelKind kernel : {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
                            KernelKind::CubicSpline}) {
    CHECK(isCompiled(kernel, tank | termBits<PressureTerm>, false));
    CHECK_FALSE(isCompiled(kernel, energy | termBits<PressureTerm>, true));
  }
  for (int dimension : {2, 3}) {
    Particles patch = test::randomPatch(dimension, dimension == 2 ? 16 : 7, kH / 1.3, 9);
    for (size_t a = 0; a < patch.owned(); ++a) patch.drho[a] = patch.de[a] = kSentinel;
    for (KernelKind kernel : {KernelKind::Wendland, KernelKind::WendlandC4,
                              KernelKind::QuinticSpline, KernelKind::CubicSpline}) {
      for (unsigned terms : {tank, energy}) {
        const std::vector<Expected> expected = patchByHand(patch, terms, kernel, dimension);
        double scale = 0.0, rhoScale = 0.0, eScale = 0.0;
        for (const Expected& e : expected) {
          scale = std::max(scale, e.f.norm());
          rhoScale = std::max(rhoScale, std::abs(e.drho));
          eScale = std::max(eScale, std::abs(e.de));
        }
        for (Over over : {Over::List, Over::Clusters}) {
          for (PairLoopPath path : {PairLoopPath::Compiled, PairLoopPath::Generic}) {
            INFO(dimension << "D, kernel " << kernelName(kernel) << ", terms " << terms
                           << (over == Over::List ? ", index list" : ", cluster pairs")
                           << (path == PairLoopPath::Generic ? ", generic" : ""));
            PairSphParams pair;
            PhysicsConfig config;
            configure(terms, kernel, pair, config);
            Particles P = patch;
            compute(P, over, pair, config, dimension, path);
            const Particles& Q = P;
            double worst = 0.0, worstRho = 0.0, worstE = 0.0;
            for (size_t a = 0; a < Q.owned(); ++a) {
              worst = std::max(worst, (Q.f[a] - expected[a].f).norm() / scale);
              worstRho = std::max(worstRho, std::abs(Q.drho[a] - expected[a].drho) / rhoScale);
              if (terms & kEnergy) {
                worstE = std::max(worstE, std::abs(Q.de[a] - expected[a].de) / eScale);
              }
            }
            CHECK(worst < 1e-12);
            CHECK(worstRho < 1e-12);
            CHECK(worstE < 1e-12);
          }
        }
      }
    }
  }
  // The run header names it.
  PairSphParams pair;
  PhysicsConfig config;
  configure(tank, KernelKind::Wendland, pair, config);
  CHECK(describePairLoop(pair, config, 2) ==
        "wendland 2D over cluster pairs, compiled for artVisc + continuity + density diffusion + "
        "density diffusion hydrostatic + gradientCorrection");
}

TEST_CASE("a listed combination is compiled for its family of kernels only", "[physics][pair]") {
  const unsigned damBreak = termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm>;
  const unsigned taitwater =
      termBits<PressureTerm, LammpsLaminarViscosityTerm, ContinuityTerm, EnergyTerm>;
  for (KernelKind kernel : {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
                            KernelKind::CubicSpline}) {
    for (bool oneMass : {false, true}) {
      CHECK(isCompiled(kernel, damBreak, oneMass));
      CHECK_FALSE(isCompiled(kernel, taitwater, oneMass));
    }
  }
  for (bool oneMass : {false, true}) {
    CHECK(isCompiled(KernelKind::Lucy, taitwater, oneMass));
    CHECK_FALSE(isCompiled(KernelKind::Lucy, damBreak, oneMass));
  }
  // The run header says which loop a scene takes.
  PairSphParams pair;
  PhysicsConfig config;
  configure(kArtVisc | kContinuity, KernelKind::Lucy, pair, config);
  CHECK(describePairLoop(pair, config, 2) ==
        "lucy 2D over cluster pairs, generic loop (not compiled) for artVisc + continuity");
  pair.kernel = KernelKind::Wendland;
  CHECK(describePairLoop(pair, config, 2) ==
        "wendland 2D over cluster pairs, compiled for artVisc + continuity");
  // And whether it takes the one-mass form (a generic loop has none).
  config.oneMass = true;
  CHECK(describePairLoop(pair, config, 2) ==
        "wendland 2D over cluster pairs, compiled for artVisc + continuity, one particle mass");
  pair.kernel = KernelKind::Lucy;
  CHECK(describePairLoop(pair, config, 2) ==
        "lucy 2D over cluster pairs, generic loop (not compiled) for artVisc + continuity");
  // A combination listed for one mass only takes the generic loop where masses differ.
  configure(kLaminar | kContinuity, KernelKind::CubicSpline, pair, config);
  config.oneMass = false;
  CHECK(describePairLoop(pair, config, 2) ==
        "cubicspline 2D over cluster pairs, generic loop (compiled for one particle mass only) "
        "for laminarVisc + continuity");
}

TEST_CASE("each listed combination has the loops of the mass forms it lists, and only those",
          "[physics][pair]") {
  const auto forms = [](KernelKind kernel, int dimension, unsigned terms, bool oneMass) {
    return withKernel(kernel, dimension, kH, [&](const auto& k) {
      using Kernel = std::decay_t<decltype(k)>;
      return selectLoop<Kernel>(Traversal::Clusters, terms, oneMass) !=
             selectLoop<Kernel>(Traversal::Clusters, kGeneric, false);
    });
  };
  for (int dimension : {2, 3}) {
    for (KernelKind kernel :
         {KernelKind::Wendland, KernelKind::WendlandC4, KernelKind::QuinticSpline,
          KernelKind::CubicSpline, KernelKind::Lucy}) {
      for (const CompiledCombination& listed : kCompiledTerms) {
        INFO(dimension << "D, kernel " << kernelName(kernel) << ", terms " << listed.terms);
        const bool family = listed.kernels == familyOf(kernel);
        CHECK(forms(kernel, dimension, listed.terms, true) == family);
        CHECK(isCompiled(kernel, listed.terms, true) == family);
        const bool several = family && listed.masses == MassForms::OneAndSeveral;
        CHECK(forms(kernel, dimension, listed.terms, false) == several);
        CHECK(isCompiled(kernel, listed.terms, false) == several);
      }
    }
  }
}
