// The kernel gradient correction (pair_style sph ... gradientCorrection; Bonet & Lok 1999): its
// matrices make the gradient of a linear field exact, equal the ones summed by hand, reach the
// ghosts, and the corrected pair forces still conserve momentum and energy.
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "gradient_correction_by_hand.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/random_patch.h"
#include "sph/force_loop.h"
#include "sph/pair_loop.h"

using namespace sph;
using namespace sph::pair_loop;

namespace {
constexpr double kH = 0.0013, kDx = kH / 1.3;

PairSphParams correctedPair(KernelKind kernel) {
  PairSphParams pair;
  pair.kernel = kernel;
  pair.h = kH;
  pair.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, 1.69e-8};
  pair.gradientCorrection = GradientCorrection{};
  return pair;
}

PhysicsConfig continuity() {
  PhysicsConfig config;
  config.continuity = true;
  return config;
}

// ½ L of every particle from the pass the loop runs, in the store's order: over cluster pairs
// (the sorted order mapped back) or over the index list.
std::vector<Eigen::Matrix3d> loopCorrections(Particles P, const PairSphParams& pair, int dimension,
                                             bool list) {
  PairArrays arrays;
  std::vector<Eigen::Matrix3d> half(P.size());
  if (list) {
    NeighborList neighbors;
    neighbors.build(P, dimension, 2.2 * kH, {}, 0);
    computePairForces(P, neighbors, pair, continuity(), dimension, 0.0, arrays);
    for (size_t i = 0; i < P.size(); ++i) half[i] = test::packedHalfL(arrays, dimension, i);
  } else {
    NeighborRanges ranges;
    ranges.build(P, dimension, 2.2 * kH);
    computePairForces(P, ranges, pair, continuity(), dimension, 0.0, arrays);
    const std::vector<std::uint32_t>& order = ranges.order();
    for (size_t k = 0; k < P.size(); ++k) half[order[k]] = test::packedHalfL(arrays, dimension, k);
  }
  return half;
}

// The corrected gradient Σ_b V_b (φ_b − φ_a) L_a ∇_a W_ab of φ = β·x at particle a, over every
// other particle within 2h (in plain doubles, as momentMatrix).
Eigen::Vector3d correctedGradient(const Particles& P, size_t a, const Eigen::Matrix3d& L,
                                  const Eigen::Vector3d& beta, KernelKind kernel, int dimension) {
  double sum[3] = {};
  const double reach2 = 4.0 * kH * kH;
  const auto x = P.x.pointers();
  withKernel(kernel, dimension, kH, [&](const auto& k) {
    for (size_t b = 0; b < P.size(); ++b) {
      if (b == a) continue;
      const double d[3] = {x[0][a] - x[0][b], x[1][a] - x[1][b],
                           dimension == 3 ? x[2][a] - x[2][b] : 0.0};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= reach2) continue;
      const double phiBA = -(beta[0] * d[0] + beta[1] * d[1] + beta[2] * d[2]);
      const double w = P.mass[b] / P.rho[b] * phiBA * k.gradFactor(std::sqrt(r2));
      for (int i = 0; i < 3; ++i) sum[i] += w * d[i];
    }
  });
  return L * Eigen::Vector3d(sum[0], sum[1], sum[2]);
}

const Eigen::Vector3d kBeta(3.0, -2.0, 0.5);
}  // namespace

TEST_CASE("the corrected gradient of a linear field is exact on a jittered lattice",
          "[physics][pair][gradientCorrection]") {
  for (int dimension : {2, 3}) {
    const int perSide = dimension == 2 ? 20 : 11;
    const Particles P = test::randomPatch(dimension, perSide, kDx, 11);
    const Eigen::Vector3d beta = dimension == 2 ? Eigen::Vector3d(3.0, -2.0, 0.0) : kBeta;
    for (KernelKind kernel : {KernelKind::Wendland, KernelKind::WendlandC4,
                              KernelKind::QuinticSpline, KernelKind::CubicSpline}) {
      INFO(dimension << "D, kernel " << kernelName(kernel));
      const PairSphParams pair = correctedPair(kernel);
      const std::vector<Eigen::Matrix3d> clusters = loopCorrections(P, pair, dimension, false);
      const std::vector<Eigen::Matrix3d> list = loopCorrections(P, pair, dimension, true);
      size_t corrected = 0, interior = 0, interiorCorrected = 0;
      for (size_t a = 0; a < P.owned(); ++a) {
        bool on = false;
        const Eigen::Matrix3d L = test::correctionByHand(P, a, kernel, dimension, kH, &on);
        // Both passes give the hand-summed L, to round-off.
        CHECK((2.0 * clusters[a] - L).norm() < 1e-12 * L.norm());
        CHECK((2.0 * list[a] - L).norm() < 1e-12 * L.norm());
        // Whether its whole support lies inside the patch (2h and the jitter of 0.3 dx).
        bool inside = true;
        for (int d = 0; d < dimension; ++d) {
          inside = inside && P.x[a][d] > 2.3 * kH && P.x[a][d] < (perSide - 1) * kDx - 2.3 * kH;
        }
        interior += inside;
        interiorCorrected += inside && on;
        if (!on) {
          CHECK((clusters[a] == 0.5 * Eigen::Matrix3d::Identity()));
          continue;
        }
        ++corrected;
        const Eigen::Vector3d gradient =
            correctedGradient(P, a, 2.0 * clusters[a], beta, kernel, dimension);
        CHECK((gradient - beta).norm() < 1e-12 * beta.norm());
      }
      // The jitter (up to 0.3 dx) leaves some with a smallest eigenvalue below the threshold
      // even with a whole support: about 6 % with Wendland C2 at h = 1.3 dx, a quarter (2D) to
      // a third (3D) with Wendland C4 and the quintic, meant for wider supports.
      const bool wide = kernel == KernelKind::WendlandC4 || kernel == KernelKind::QuinticSpline;
      CHECK(interior > 20);
      CHECK(interiorCorrected > (wide ? 0.6 : 0.85) * static_cast<double>(interior));
      CHECK(corrected > interiorCorrected);
      // The corners and edges have too little support: left uncorrected.
      CHECK(corrected < P.owned());
    }
  }
}

TEST_CASE("periodic images take their source's gradient correction",
          "[physics][pair][gradientCorrection]") {
  for (int dimension : {2, 3}) {
    // A jittered lattice periodic in every direction, with its images within the cutoff.
    const int perSide = dimension == 2 ? 14 : 7;
    Particles P = test::randomPatch(dimension, perSide, kDx, 5);
    const double length = perSide * kDx, cutoff = 2.2 * kH;
    const size_t owned = P.owned();
    const int nz = dimension == 3 ? 1 : 0;
    for (size_t i = 0; i < owned; ++i) {
      for (int sx = -1; sx <= 1; ++sx) {
        for (int sy = -1; sy <= 1; ++sy) {
          for (int sz = -nz; sz <= nz; ++sz) {
            if (sx == 0 && sy == 0 && sz == 0) continue;
            const Vec3 shift(sx * length, sy * length, sz * length);
            const Vec3 x = std::as_const(P).x[i] + shift;
            bool near = true;
            for (int d = 0; d < dimension; ++d) {
              near = near && x[d] > -cutoff - 0.5 * kDx && x[d] < length + cutoff;
            }
            if (near) P.addGhost(static_cast<std::uint32_t>(i), shift);
          }
        }
      }
    }
    P.refreshPeriodicGhosts();
    REQUIRE(P.ghosts() > 0);
    const PairSphParams pair = correctedPair(KernelKind::Wendland);
    for (bool list : {false, true}) {
      INFO(dimension << "D, " << (list ? "index list" : "cluster pairs"));
      const std::vector<Eigen::Matrix3d> half = loopCorrections(P, pair, dimension, list);
      for (size_t g = owned; g < P.size(); ++g) {
        CHECK((half[g] == half[P.ghostSource[g - owned]]));
      }
      // Every particle has its whole support: each is the L by hand over owned and images,
      // and exact where corrected (the images carry the unwrapped positions); the jitter
      // leaves a few uncorrected.
      const Eigen::Vector3d beta = dimension == 2 ? Eigen::Vector3d(3.0, -2.0, 0.0) : kBeta;
      size_t corrected = 0;
      for (size_t a = 0; a < owned; ++a) {
        bool on = false;
        const Eigen::Matrix3d L =
            test::correctionByHand(P, a, KernelKind::Wendland, dimension, kH, &on);
        CHECK((2.0 * half[a] - L).norm() < 1e-12 * L.norm());
        if (!on) continue;
        ++corrected;
        const Eigen::Vector3d gradient =
            correctedGradient(P, a, 2.0 * half[a], beta, KernelKind::Wendland, dimension);
        CHECK((gradient - beta).norm() < 1e-12 * beta.norm());
      }
      CHECK(corrected > 0.85 * static_cast<double>(owned));
    }
  }
}

TEST_CASE("the corrected pair forces conserve momentum and energy",
          "[physics][pair][gradientCorrection]") {
  for (int dimension : {2, 3}) {
    Particles patch = test::randomPatch(dimension, dimension == 2 ? 24 : 9, kDx, 7);
    for (size_t a = 0; a < patch.owned(); ++a) patch.e[a] = 1.0;
    PairSphParams pair = correctedPair(KernelKind::Wendland);
    PhysicsConfig config = continuity();
    config.energy = true;
    // The compiled combination's terms (the generic loop here: with the energy equation).
    config.diffusionDelta = 0.1;
    config.diffusionHydrostatic = true;
    config.gravity = Vec3(0.0, -9.81, 0.0);
    config.gravityFixes = 1;
    Particles P = patch;
    NeighborRanges ranges;
    ranges.build(P, dimension, 2.2 * kH);
    PairArrays arrays;
    computePairForces(P, ranges, pair, config, dimension, 0.0, arrays);
    const Particles& Q = P;
    Vec3 total = Vec3::Zero();
    double scale = 0.0, power = 0.0, powerScale = 0.0;
    for (size_t a = 0; a < Q.owned(); ++a) {
      total += Q.f[a];
      scale += Q.f[a].norm();
      // d/dt of kinetic plus internal energy: v·f + m de/dt.
      const double kinetic = Q.v[a].dot(Q.f[a]), internal = Q.mass[a] * Q.de[a];
      power += kinetic + internal;
      powerScale += std::abs(kinetic) + std::abs(internal);
    }
    INFO(dimension << "D");
    CHECK(total.norm() < 1e-14 * scale);
    CHECK(std::abs(power) < 1e-13 * powerScale);
    // The correction acts: the forces differ from the uncorrected ones.
    Particles plain = patch;
    pair.gradientCorrection.reset();
    PairArrays other;
    computePairForces(plain, ranges, pair, config, dimension, 0.0, other);
    double change = 0.0;
    for (size_t a = 0; a < Q.owned(); ++a) {
      change += (Q.f[a] - std::as_const(plain).f[a]).norm();
    }
    CHECK(change > 1e-3 * scale);
  }
}
