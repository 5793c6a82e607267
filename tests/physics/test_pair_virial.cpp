// The pair forces' virial Σ_pairs x_ab·f_ab (thermo press): against Σ_a x_a·F_a where there are
// no images, over both traversals and both paths; on a periodic lattice at rest, the virial
// pressure equals the pressure P the particles carry.
#include <catch2/catch.hpp>
#include <cmath>

#include "../commands/test_session.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "neighbor/random_patch.h"
#include "scene_builder.h"
#include "sph/force_loop.h"
#include "sph/kernels.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("the pair virial is the sum of x·f over the particles where no pair crosses a face",
          "[physics][virial]") {
  for (int dimension : {2, 3}) {
    for (PairLoopPath path : {PairLoopPath::Compiled, PairLoopPath::Generic}) {
      Particles P = test::randomPatch(dimension, dimension == 2 ? 24 : 9, 0.001, 11);
      PairSphParams pair;
      pair.kernel = KernelKind::Wendland;
      pair.h = 0.0013;
      pair.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, 1.69e-8};
      pair.laminarVisc = LaminarViscosity{1e-6};
      PhysicsConfig config;
      config.continuity = true;
      const double cutoff = 2.2 * pair.h;
      NeighborList list;
      list.build(P, dimension, cutoff, {}, 0);
      NeighborRanges ranges;
      ranges.build(P, dimension, cutoff);
      PairArrays arrays;
      double byList = 0.0, byClusters = 0.0;
      Particles Q = P;
      computePairForces(P, list, pair, config, dimension, 0.0, arrays, path, &byList);
      computePairForces(Q, ranges, pair, config, dimension, 0.0, arrays, path, &byClusters);
      // Every pair is within the patch: Σ_pairs x_ab·f_ab = Σ_a x_a·F_a (F_a = Σ_b f_ab).
      double direct = 0.0, scale = 0.0;
      for (size_t a = 0; a < P.owned(); ++a) {
        const double xf = Vec3(P.x[a]).dot(Vec3(P.f[a]));
        direct += xf;
        scale += std::abs(xf);
      }
      INFO(dimension << "D, " << (path == PairLoopPath::Generic ? "generic" : "compiled"));
      REQUIRE(std::abs(direct) > 1e-3 * scale);  // not a sum that cancels to nothing
      CHECK(byList == Approx(direct).epsilon(1e-11));
      CHECK(byClusters == Approx(direct).epsilon(1e-11));
    }
  }
}

TEST_CASE("thermo press on a periodic lattice at rest is the particles' pressure",
          "[physics][virial]") {
  // Uniform P and rho, at rest: the virial pressure -Σ m_a m_b (2P/rho^2) x_ab·∇W /(d V)
  // is P Σ_b (m_b/rho) x_ab·∇_a W_ab / (-d), which the kernel's normalisation makes P. Every
  // particle's pairs through the faces count once: with the images counted twice or not at
  // all it would be off by far more than the lattice sum's error.
  for (int dimension : {2, 3}) {
    TestSession t;
    System& s = t.session().system();
    const double dx = 0.001, L = (dimension == 2 ? 12 : 8) * dx;
    test::makeBox(s, dimension, Vec3::Zero(), Vec3(L, L, dimension == 2 ? 0.1 : L),
                  BoundaryKind::Periodic);
    test::fillLattice(s, Vec3::Zero(), Vec3(L, L, dimension == 2 ? 0.0 : L), dx, 1000.0);
    const double P0 = 2.0e4;
    REQUIRE_FALSE(
        t.run("pair_style sph wendland 0.0013\n"
              "fix eos all sph/pressure Tait 1e5 1000 7 " +
              std::to_string(P0) +
              "\n"
              "variable p equal press\n"
              "thermo_style custom step press v_p\nthermo 1\nrun 0\n"));
    INFO(dimension << "D");
    const std::string log = t.output();
    const double press = t.session().expressionHost().variable("p");
    // The lattice's sum Σ_b dx^d x_ab·∇W_ab/(-d), which the continuum makes 1: 0.974 (2D)
    // and 0.979 (3D) for Wendland's kernel at H = 1.3 dx.
    const double sum = withKernel(KernelKind::Wendland, dimension, 0.0013, [&](const auto& k) {
      double total = 0.0;
      const int reach = 3, nz = dimension == 3 ? reach : 0;
      for (int i = -reach; i <= reach; ++i) {
        for (int j = -reach; j <= reach; ++j) {
          for (int l = -nz; l <= nz; ++l) {
            const double r = dx * std::sqrt(double(i * i + j * j + l * l));
            if (r > 0.0 && r < 2 * 0.0013)
              total += std::pow(dx, dimension) * k.gradFactor(r) * r * r;
          }
        }
      }
      return total / -dimension;
    });
    CHECK(sum == Approx(1.0).epsilon(0.03));
    CHECK(press == Approx(P0 * sum).epsilon(1e-10));
    CHECK(log.find("press") != std::string::npos);
  }
}

TEST_CASE("press in a variable outside the thermo steps is refused with its reason",
          "[output][virial]") {
  TestSession t;
  System& s = t.session().system();
  const double dx = 0.001, L = 8 * dx;
  test::makeBox(s, 2, Vec3::Zero(), Vec3(L, L, 0.1), BoundaryKind::Periodic);
  test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0.0), dx, 1000.0);
  REQUIRE_FALSE(t.run("pair_style sph wendland 0.0013\nthermo 0\nrun 0\n"));
  CHECK(t.errorOf("print \"$(press)\"") ==
        "ERROR: in expression 'press': the pair forces' virial, which press needs, is computed "
        "only at the steps whose thermo output asks for press; step 0 has none (in.test:1)");
}

TEST_CASE("a run that continues the last one prints press at its start", "[physics][virial]") {
  // The first run prints no press; the second continues it (the same state, its forces kept)
  // and prints press at its first line from the virial of the state's pair forces.
  const auto scene = [](TestSession& t, const std::string& first) {
    System& s = t.session().system();
    const double dx = 0.001, L = 10 * dx;
    test::makeBox(s, 2, Vec3::Zero(), Vec3(L, L, 0.1), BoundaryKind::Periodic);
    test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0.0), dx, 1000.0);
    test::randomVelocities(s, 0.05, 3);
    REQUIRE_FALSE(
        t.run("pair_style sph wendland 0.0013 artVisc 0.1 0 20 1.69e-8\n"
              "fix eos all sph/pressure Tait 1e5 1000 7 2e4\nfix rho all sph/density/continuity\n"
              "fix nve all nve/sph\ntimestep 1e-5\nthermo 0\n" +
              first + "run 4\n"));
  };
  TestSession a, b;
  scene(a, "thermo_style custom step press\nvariable p equal press\n");
  scene(b, "");
  const double atEnd = a.session().expressionHost().variable("p");
  b.output();
  REQUIRE_FALSE(b.run("thermo_style custom step press\nvariable p equal press\nrun 0\n"));
  CHECK(b.output().find("continues the last run") != std::string::npos);
  // As LAMMPS, whose set-up recomputes the forces: from the state at the end of the step, not
  // the predicted one the step used.
  CHECK(b.session().expressionHost().variable("p") == Approx(atEnd).epsilon(1e-4));
}
