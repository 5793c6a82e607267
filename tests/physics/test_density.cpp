// Summation density on a lattice, and periodic images keeping every particle's neighbours.
#include <catch2/catch.hpp>
#include <map>

#include "../commands/test_session.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/periodic_ghosts.h"
#include "neighbor/random_patch.h"
#include "output/particle_fields.h"
#include "scene_builder.h"
#include "sph/force_loop.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("summation density on a uniform lattice is rho0 within 1% in the bulk", "[physics]") {
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    for (int dimension : {2, 3}) {
      System s;
      const double dx = 0.001, L = (dimension == 2 ? 16 : 10) * dx;
      test::makeBox(s, dimension, Vec3::Zero(), Vec3(L, L, L), BoundaryKind::Fixed);
      test::fillLattice(s, Vec3::Zero(), Vec3(L, L, L), dx, 1000.0);
      PairSphParams pair;
      pair.kernel = kernel;
      pair.h = 1.5 * dx;  // (Wendland at 1.3 dx sums to 1.05% below rho0 in 2D)
      NeighborList list;
      list.build(s.particles, dimension, 2 * pair.h, {}, 0);
      summationDensity(s.particles, list, pair, dimension, 1u);
      double worst = 0.0;
      size_t bulk = 0;
      const Vec3 centre = Vec3::Constant(0.5 * L);
      for (size_t i = 0; i < s.particles.owned(); ++i) {
        Vec3 offset = s.particles.x[i] - centre;
        if (dimension == 2) offset.z() = 0;
        if (offset.cwiseAbs().maxCoeff() > 0.5 * L - 2 * pair.h - dx) continue;
        worst = std::max(worst, std::abs(s.particles.rho[i] / 1000.0 - 1.0));
        ++bulk;
      }
      INFO((kernel == KernelKind::Wendland ? "wendland " : "cubicspline ") << dimension << "D");
      REQUIRE(bulk > 0);
      CHECK(worst < 0.01);
      // A free surface shows as a lower density (about half at a flat face).
      CHECK(s.particles.rho[0] < 0.8 * 1000.0);
    }
  }
}

TEST_CASE("a particle crossing a periodic face keeps its neighbours", "[physics]") {
  TestSession t;
  System& s = t.session().system();
  const double dx = 0.001, L = 12 * dx;
  test::makeBox(s, 2, Vec3::Zero(), Vec3(L, L, 0.1), BoundaryKind::Periodic);
  test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0), dx, 1000.0);
  s.particles.v.assign(s.particles.size(), Vec3(1.0, 0.3, 0.0));  // drift across the faces
  // Summation density is Σ m W over neighbours: it stays rho(lattice) for every particle only
  // if each one keeps all its neighbours while it and they cross faces.
  REQUIRE_FALSE(
      t.run("pair_style sph wendland 0.0013\nfix rho all sph/density/summation\n"
            "fix nve all nve/sph\ntimestep 5e-5\nthermo 0\nrun 1\n"));
  const double reference = s.particles.rho[0];
  std::map<std::int64_t, Vec3> start;
  for (size_t i = 0; i < s.particles.owned(); ++i) start[s.particles.id[i]] = s.particles.x[i];
  REQUIRE_FALSE(t.run("run 400\n"));  // 20 mm in x: every particle crosses the x face
  double lo = 1e300, hi = 0;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    lo = std::min(lo, s.particles.rho[i]);
    hi = std::max(hi, s.particles.rho[i]);
  }
  CHECK(lo == Approx(reference).epsilon(1e-12));
  CHECK(hi == Approx(reference).epsilon(1e-12));
  // Everyone is still inside the box, and has moved.
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    CHECK(s.box.inside(s.particles.x[i], 2));
  }
  CHECK(s.time == Approx(401 * 5e-5));
  // The image counts follow: x + ix L is where the drift took each particle, and dump's xu
  // writes it.
  int crossedTwice = 0;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    const Vec3 moved = start.at(s.particles.id[i]) + Vec3(1.0, 0.3, 0.0) * (400 * 5e-5);
    for (size_t d = 0; d < 2; ++d) {
      CHECK(s.particles.x[i][d] + s.particles.image[d][i] * L == Approx(moved[d]).margin(1e-12));
    }
    crossedTwice += s.particles.image[0][i] == 2;
  }
  CHECK(crossedTwice > 0);
  const std::vector<double> xu = outputValues(s, *coordinateField("xu"));
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    CHECK(xu[i] == s.particles.x[i][0] + s.particles.image[0][i] * L);
  }
}

TEST_CASE("summation density over cluster pairs equals the index list's", "[physics][density]") {
  for (int dimension : {2, 3}) {
    for (bool quadric : {false, true}) {
      // A jittered lattice with periodic images, as a run has it.
      Particles P = test::randomPatch(dimension, dimension == 2 ? 30 : 10, 0.001, 7);
      PairSphParams pair;
      pair.kernel = KernelKind::Lucy;
      pair.h = 0.0013;
      const double cutoff = 2.2 * pair.h;
      NeighborList list;
      list.build(P, dimension, cutoff, {}, 0);
      NeighborRanges ranges;
      ranges.build(P, dimension, cutoff);
      Particles byList = P, byClusters = P;
      summationDensity(byList, list, pair, dimension, 1u, quadric);
      summationDensity(byClusters, ranges, pair, dimension, 1u, quadric);
      INFO(dimension << "D" << (quadric ? ", quadric" : ", Lucy"));
      double worst = 0.0;
      for (size_t i = 0; i < P.owned(); ++i) {
        worst = std::max(worst, std::abs(byClusters.rho[i] / byList.rho[i] - 1.0));
      }
      CHECK(worst < 1e-13);
    }
  }
}

TEST_CASE("a run's summation density sees where the periodic images are now",
          "[physics][density]") {
  // A lattice drifting across the periodic faces (no pressure, so no forces): each step's
  // kernel sum must come from this step's ghost positions, as a sum over the index list of the
  // final positions gives it. With the images a step behind it is off by 5 % at the faces.
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\n"
            "lattice sq 0.001\n"
            "region box block 0 12 0 12 -0.5 0.5\n"
            "create_box 1 box\n"
            "create_atoms 1 box\n"
            "mass 1 1e-3\n"
            "set group all density 1000\n"
            "velocity all set 0.5 0.2 0\n"
            "pair_style sph lucy 0.0013\n"
            "pair_coeff * *\n"
            "fix rho all sph/density/summation\n"
            "fix nve all nve/sph\n"
            "timestep 2e-4\n"
            "thermo 0\n"
            "run 7\n"));
  const System& s = t.session().system();
  Particles P = s.particles;
  createPeriodicGhosts(P, s.box, 2, 2.2 * s.pair->h);
  NeighborList list;
  list.build(P, 2, 2.2 * s.pair->h, {}, 0);
  summationDensity(P, list, *s.pair, 2, 1u);
  double worst = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    worst = std::max(worst, std::abs(s.particles.rho[i] / P.rho[i] - 1.0));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("a Shepard filter outlasts its step where continuity also integrates the density",
          "[physics][density]") {
  // At rest with no pressure nothing moves and drho/dt = 0, so after one step with the filter
  // every step the density is the filter applied twice (at the set-up, then in the step).
  // nve/sph's final half step restored the unfiltered value until the filter's change was
  // carried into its half-step density.
  TestSession t;
  System& s = t.session().system();
  const double dx = 0.001, L = 10 * dx;
  test::makeBox(s, 2, Vec3::Zero(), Vec3(L, L, 0.1), BoundaryKind::Fixed);
  test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0), dx, 1000.0);
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    s.particles.rho[i] = s.particles.rhoHalf[i] = 1000.0 * (1.0 + 0.01 * std::sin(7.0 * i));
  }
  Particles expected = s.particles;
  PairSphParams pair;
  pair.kernel = KernelKind::Wendland;
  pair.h = 0.0013;
  NeighborList list;
  list.build(expected, 2, 2 * pair.h, {}, 0);
  shepardDensity(expected, list, pair, 2, 1u);
  const Particles once = expected;
  shepardDensity(expected, list, pair, 2, 1u);
  REQUIRE_FALSE(
      t.run("pair_style sph wendland 0.0013\nfix rho all sph/density/continuity\n"
            "fix corr all sph/density/corr shepard every 1\nfix nve all nve/sph\n"
            "timestep 1e-5\nthermo 0\nrun 1\n"));
  std::map<std::int64_t, size_t> at;
  for (size_t i = 0; i < expected.owned(); ++i) at[expected.id[i]] = i;
  double worst = 0.0, filteredOnce = 0.0;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    const size_t k = at.at(s.particles.id[i]);
    worst = std::max(worst, std::abs(s.particles.rho[i] / expected.rho[k] - 1.0));
    filteredOnce = std::max(filteredOnce, std::abs(once.rho[k] / expected.rho[k] - 1.0));
  }
  CHECK(worst < 1e-13);
  CHECK(filteredOnce > 1e-4);  // what the lost filter would have left
}
