// fix sph/shift (Fickian particle shifting, Lind et al. 2012): a uniform periodic lattice
// stays put, a perturbed one becomes more uniform, and the error texts of its arguments.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "../commands/test_session.h"
#include "core/log.h"
#include "fixes/fix_sph_shift.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/periodic_ghosts.h"
#include "scene_builder.h"
#include "sph/kernels.h"
#include "state/run_context.h"

using namespace sph;
using sph::test::TestSession;

namespace {
constexpr double kDx = 0.01, kL = 20 * kDx;

// A periodic 20 x 20 lattice of spacing dx, moving at U = 1 in x (so D = A h U dt > 0 and the
// velocity correction has nothing to do), h = 2 dx, dt = 0.05 h / U.
void makeLattice(System& s, KernelKind kernel) {
  test::makeBox(s, 2, Vec3::Zero(), Vec3(kL, kL, 0.1), BoundaryKind::Periodic);
  test::fillLattice(s, Vec3::Zero(), Vec3(kL, kL, 0), kDx, 1.0);
  PairSphParams pair;
  pair.kernel = kernel;
  pair.h = 2.0 * kDx;
  s.pair = pair;
  s.dt = 0.05 * pair.h;
  for (size_t i = 0; i < s.particles.owned(); ++i) s.particles.v[i] = Vec3(1.0, 0.0, 0.0);
}

// Wraps, makes the ghosts and the list (as a neighbour-list build does), then shifts once.
void shiftOnce(System& s, FixSphShift& fix, NeighborList& list) {
  const double cutoff = 2.0 * s.pair->h;
  s.particles.clearGhosts();
  wrapPeriodic(s.particles, s.box, 2);
  createPeriodicGhosts(s.particles, s.box, 2, cutoff);
  list.build(s.particles, 2, cutoff, {}, 0);
  Log log;
  RunContext context{s, log, list, {}, 0.0};
  fix.endOfStep(context);
}

// Relative spread (max - min over mean) of the kernel sums C_a = Σ_b V_b W_ab, self included.
double kernelSumSpread(System& s) {
  const double cutoff = 2.0 * s.pair->h;
  s.particles.clearGhosts();
  wrapPeriodic(s.particles, s.box, 2);
  createPeriodicGhosts(s.particles, s.box, 2, cutoff);
  NeighborList list;
  list.build(s.particles, 2, cutoff, {}, 0);
  const Particles& P = s.particles;
  double lo = 1e300, hi = -1e300, sum = 0.0;
  withKernel(s.pair->kernel, 2, s.pair->h, [&](const auto& kernel) {
    for (size_t a = 0; a < P.owned(); ++a) {
      double C = P.mass[a] / P.rho[a] * kernel.W(0.0);
      for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
        C += P.mass[*it] / P.rho[*it] * kernel.W((P.x[a] - P.x[*it]).norm());
      }
      lo = std::min(lo, C), hi = std::max(hi, C), sum += C;
    }
  });
  return (hi - lo) / (sum / static_cast<double>(P.owned()));
}
}  // namespace

TEST_CASE("particle shifting leaves a uniform periodic lattice where it is", "[physics][shift]") {
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    System s;
    makeLattice(s, kernel);
    const VectorField before = s.particles.x.prefix(s.particles.owned());
    FixSphShift fix("s", "all", 1u, 2.0, 0.2, true);
    NeighborList list;
    shiftOnce(s, fix, list);
    double worst = 0.0, dv = 0.0;
    for (size_t i = 0; i < s.particles.owned(); ++i) {
      worst = std::max(worst, (s.particles.x[i] - before[i]).norm());
      dv = std::max(dv, (s.particles.v[i] - Vec3(1.0, 0.0, 0.0)).norm());
    }
    // ∇C = 0 by symmetry: what is left is round-off in the pair sums.
    CHECK(worst < 1e-12 * kDx);
    CHECK(dv < 1e-12);
  }
}

TEST_CASE("particle shifting makes a perturbed lattice more uniform", "[physics][shift]") {
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    System s;
    makeLattice(s, kernel);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> u(-0.15 * kDx, 0.15 * kDx);
    for (size_t i = 0; i < s.particles.owned(); ++i) {
      s.particles.x[i] += Vec3(u(random), u(random), 0.0);
    }
    const double spread0 = kernelSumSpread(s);
    FixSphShift fix("s", "all", 1u, 2.0, 0.2, true);
    NeighborList list;
    double largest = 0.0;
    for (int k = 0; k < 20; ++k) {
      const VectorField before = s.particles.x.prefix(s.particles.owned());
      shiftOnce(s, fix, list);
      for (size_t i = 0; i < s.particles.owned(); ++i) {
        largest = std::max(largest, (s.particles.x[i] - before[i]).norm());
      }
    }
    const double spread = kernelSumSpread(s);
    INFO((kernel == KernelKind::Wendland ? "wendland" : "cubicspline")
         << ": spread " << spread0 << " -> " << spread << ", largest shift " << largest / kDx
         << " dx");
    CHECK(spread0 > 0.01);
    CHECK(spread < 0.5 * spread0);
    CHECK(largest <= 0.2 * kDx * (1 + 1e-12));  // the cap (max 0.2, V_a = dx^2)
  }
}

TEST_CASE("fix sph/shift error texts", "[commands][shift]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fix s all sph/shift",
       "fix sph/shift: expected A [max F] [correct yes|no] after sph/shift, "
       "got 0 arguments"},
      {"fix s all sph/shift 0",
       "fix sph/shift: expected A, the shifting coefficient (> 0, about 2), got '0'"},
      {"fix s all sph/shift 2 cap 0.1", "fix sph/shift: expected max or correct, got 'cap'"},
      {"fix s all sph/shift 2 max -1",
       "fix sph/shift: expected F, the largest shift per step in particle spacings (> 0), got "
       "'-1'"},
      {"fix s all sph/shift 2 correct maybe",
       "fix sph/shift: expected yes or no after correct, got 'maybe'"},
      {"fix s all sph/shift 2 max",
       "fix sph/shift: expected F, the largest shift per step in "
       "particle spacings (> 0), got nothing"},
  };
  for (const auto& [line, expected] : cases) {
    TestSession t;
    INFO(line);
    CHECK(t.errorOf(line) == "ERROR: " + expected + " (in.test:1)");
    CHECK(t.session().system().fixes.empty());
  }
  TestSession t;
  REQUIRE_FALSE(t.run("fix s all sph/shift 2 max 0.1 correct no\n"));
  REQUIRE(t.session().system().fixes.size() == 1);
  CHECK(t.session().system().fixes[0]->describe() == "sph/shift A = 2 max = 0.1 dx correct no");
}
