// The sorted candidate runs hold every neighbour within the cutoff exactly once, and the pair
// loop over them gives the forces of the loop over the index list.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "sph/force_loop.h"

using namespace sph;

namespace {
// A jittered lattice patch with random velocities, densities and pressures (some negative).
Particles randomPatch(int dimension, int perSide, double dx, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx), unit(-1.0, 1.0);
  Particles P;
  const int nz = dimension == 3 ? perSide : 1;
  std::int64_t id = 1;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < perSide; ++j) {
      for (int i = 0; i < perSide; ++i) {
        Vec3 x(i * dx + jitter(random), j * dx + jitter(random),
               dimension == 3 ? k * dx + jitter(random) : 0.0);
        const size_t a = P.addOwned(id++, 1, x, 1e-3 * (1.0 + 0.1 * unit(random)),
                                    1000.0 * (1.0 + 0.01 * unit(random)));
        P.v[a] = Vec3(unit(random), unit(random), dimension == 3 ? unit(random) : 0.0);
        P.p[a] = 500.0 * unit(random);
        P.soundSpeed[a] = 20.0 + unit(random);
      }
    }
  }
  return P;
}
}  // namespace

TEST_CASE("candidate runs hold every pair within the cutoff exactly once", "[neighbor]") {
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    const double dx = 0.001, cutoff = 2.86 * dx;
    const Particles P = randomPatch(dimension, dimension == 2 ? 30 : 10, dx, 11);
    NeighborRanges ranges;
    ranges.build(P, dimension, cutoff);
    REQUIRE(ranges.runsPerParticle() == (dimension == 3 ? 9 : 3));
    size_t pairs = 0;
    for (size_t i = 0; i < P.owned(); ++i) {
      std::multiset<std::uint32_t> seen;
      for (int r = 0; r < ranges.runsPerParticle(); ++r) {
        const NeighborRanges::Run run = ranges.runs(i)[r];
        for (std::uint32_t k = run.start; k < run.start + run.length; ++k) {
          seen.insert(ranges.order()[k]);
        }
      }
      for (std::uint32_t j : seen) CHECK(seen.count(j) == 1);  // no particle twice
      for (size_t j = 0; j < P.size(); ++j) {
        if (j == i || (P.x[i] - P.x[j]).norm() >= cutoff) continue;
        ++pairs;
        if (!seen.count(static_cast<std::uint32_t>(j))) FAIL("pair " << i << ", " << j);
      }
    }
    CHECK(pairs > 10 * P.owned());
    // Not a brute-force search: measured 1.8 candidates per neighbour in 2D, 2.8 in 3D
    // (a box of 3 x 3 cells of the cutoff would give 2.9 and 6.4).
    const double perNeighbor = static_cast<double>(ranges.candidates()) / pairs;
    INFO("candidates per neighbour " << perNeighbor);
    CHECK(perNeighbor < (dimension == 2 ? 2.2 : 3.0));
    for (size_t i = 0; i < P.size(); ++i) CHECK(ranges.order()[ranges.sortedIndex(i)] == i);
  }
}

TEST_CASE("the pair loop over candidate runs equals the loop over the index list",
          "[neighbor][pair]") {
  for (int dimension : {2, 3}) {
    for (KernelKind kernel : {KernelKind::Wendland, KernelKind::CubicSpline}) {
      for (bool ghosts : {false, true}) {
        INFO(dimension << "D, kernel " << static_cast<int>(kernel) << (ghosts ? ", ghosts" : ""));
        const double dx = 0.001;
        const int perSide = dimension == 2 ? 24 : 9;
        Particles byList = randomPatch(dimension, perSide, dx, 5);
        if (ghosts) {
          // Images of the lowest rows above the top, as a periodic y boundary makes them.
          for (size_t i = 0; i < byList.owned(); ++i) {
            if (byList.x[i][1] < 3.0 * dx) byList.addGhost(i, Vec3(0.0, perSide * dx, 0.0));
          }
          byList.refreshGhosts();
          REQUIRE(byList.ghosts() > 0);
        }
        PairSphParams pair;
        pair.kernel = kernel;
        pair.h = 1.3 * dx;
        pair.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, 0.01 * pair.h * pair.h};
        pair.tensCorr = TensileCorrection{0.2, std::nullopt};
        pair.laminarVisc = LaminarViscosity{1e-6};
        PhysicsConfig config;
        config.continuity = config.energy = true;
        config.diffusionDelta = 0.1;
        Particles byRuns = byList;
        const double cutoff = 2.2 * pair.h;
        NeighborList list;
        list.build(byList, dimension, cutoff, {}, 0);
        computePairForces(byList, list, pair, config, dimension, dx);
        NeighborRanges ranges;
        ranges.build(byRuns, dimension, cutoff);
        PairArrays arrays;
        computePairForces(byRuns, ranges, pair, config, dimension, dx, arrays);
        double fScale = 0.0, rhoScale = 0.0, eScale = 0.0;
        for (size_t i = 0; i < byList.owned(); ++i) {
          fScale = std::max(fScale, byList.f[i].norm());
          rhoScale = std::max(rhoScale, std::abs(byList.drho[i]));
          eScale = std::max(eScale, std::abs(byList.de[i]));
        }
        REQUIRE(fScale > 0.0);
        REQUIRE(rhoScale > 0.0);
        REQUIRE(eScale > 0.0);
        double worst = 0.0;
        for (size_t i = 0; i < byList.owned(); ++i) {
          worst = std::max({worst, (byList.f[i] - byRuns.f[i]).norm() / fScale,
                            std::abs(byList.drho[i] - byRuns.drho[i]) / rhoScale,
                            std::abs(byList.de[i] - byRuns.de[i]) / eScale});
        }
        CHECK(worst < 1e-12);  // the same sums in another order
        if (ghosts) continue;
        // Without ghosts the runs' loop applies Newton's third law (each pair once): the pair
        // forces sum to zero and, with the columns coloured, two threads give the same bits.
        Vec3 total = Vec3::Zero();
        for (size_t i = 0; i < byRuns.owned(); ++i) total += byRuns.f[i].vec();
        INFO("net pair force / largest force " << total.norm() / fScale);
        CHECK(total.norm() < 1e-12 * fScale);
        const int threads = omp_get_max_threads();
        omp_set_num_threads(2);
        Particles twoThreads = byRuns;
        computePairForces(twoThreads, ranges, pair, config, dimension, dx, arrays);
        omp_set_num_threads(threads);
        bool identical = true;
        for (size_t i = 0; i < byRuns.owned(); ++i) {
          identical = identical && twoThreads.f[i] == byRuns.f[i] &&
                      twoThreads.drho[i] == byRuns.drho[i] && twoThreads.de[i] == byRuns.de[i];
        }
        CHECK(identical);
      }
    }
  }
}
