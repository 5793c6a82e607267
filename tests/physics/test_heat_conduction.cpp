// Heat conduction: the pair formula of each form for two particles by hand, the conservation
// of the total energy, a step of e against the diffusion equation's solution, and LAMMPS's
// pair style as a script writes it.
#include <catch2/catch.hpp>
#include <cmath>

#include "../commands/test_session.h"
#include "neighbor/neighbor_list.h"
#include "sph/force_loop.h"
#include "sph/kernels.h"

using namespace sph;
using sph::test::TestSession;

namespace {
constexpr double kH = 0.0013, kD = 3e-4;

// Two particles of unequal mass, density and energy within 2h; de/dt of both from the loop.
struct TwoParticles {
  Particles P;
  explicit TwoParticles(int dimension, bool lammpsForm) {
    P.addOwned(1, 1, Vec3(0.0, 0.0, 0.0), 1.0e-3, 1010.0);
    P.addOwned(2, 1, Vec3(0.0009, 0.0004, dimension == 3 ? 0.0003 : 0.0), 1.5e-3, 990.0);
    P.e[0] = 3.0, P.e[1] = 1.25;
    PairSphParams pair;
    pair.kernel = KernelKind::Lucy;
    pair.h = kH;
    pair.heatConduction = HeatConduction{kD, lammpsForm};
    NeighborList list;
    list.build(P, dimension, 2 * kH, {}, 0);
    computePairForces(P, list, pair, PhysicsConfig{}, dimension, 0.0);
  }
};
}  // namespace

TEST_CASE("heat conduction diffuses e in Cleary and Monaghan's form and conserves m e",
          "[physics][heat]") {
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    TwoParticles two(dimension, false);
    const Particles& P = two.P;
    const double r = (P.x[0] - P.x[1]).norm();
    const double F =
        withKernel(KernelKind::Lucy, dimension, kH, [&](const auto& k) { return k.gradFactor(r); });
    REQUIRE(F < 0.0);
    const double ra = P.rho[0], rb = P.rho[1], ma = P.mass[0], mb = P.mass[1];
    const double exchange = kD * (ra + rb) / (ra * rb) * (P.e[0] - P.e[1]) * F;
    CHECK(P.de[0] == Approx(mb * exchange).epsilon(1e-13));
    CHECK(P.de[1] == Approx(-ma * exchange).epsilon(1e-13));
    CHECK(P.de[0] < 0.0);  // the hotter particle cools
    CHECK(std::abs(ma * P.de[0] + mb * P.de[1]) < 1e-15 * std::abs(ma * P.de[0]));
    CHECK(P.f[0].norm() == 0.0);  // no pressure, no force
  }
}

TEST_CASE("LAMMPS's sph/heatconduction diffuses m e, with LAMMPS's kernel written out",
          "[physics][heat]") {
  for (int dimension : {2, 3}) {
    INFO(dimension << "D");
    TwoParticles two(dimension, true);
    const Particles& P = two.P;
    // LAMMPS's pair_sph_heatconduction.cpp with its support h = 2 H: wfd = -c (h - r)^2 / h^(d+4)
    // with c = 60/pi in 2D and 315/(4 pi) in 3D, desph_i += deltaE and desph_j -= deltaE.
    const double h = 2 * kH, r = (P.x[0] - P.x[1]).norm();
    const double c = dimension == 2 ? 19.098593171027440292 : 25.066903536973515383;
    const double wfd = -c * (h - r) * (h - r) / std::pow(h, dimension + 4);
    const double ra = P.rho[0], rb = P.rho[1], ma = P.mass[0], mb = P.mass[1];
    const double deltaE =
        2 * ma * mb / (ma + mb) * (ra + rb) / (ra * rb) * kD * (ma * P.e[0] - mb * P.e[1]) * wfd;
    CHECK(P.de[0] == Approx(deltaE / ma).epsilon(1e-12));
    CHECK(P.de[1] == Approx(-deltaE / mb).epsilon(1e-12));
  }
}

TEST_CASE("a step in e spreads as the diffusion equation's erf solution", "[physics][heat]") {
  // A 2D strip of 100 x 6 particles, periodic in y; e = 1 left of x = 0.495 m and 2 right of
  // it. Until the spreading reaches the ends, e(x, t) = 1.5 + 0.5 erf((x - 0.495)/(2 sqrt(D t))).
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\n"
            "boundary f p p\n"
            "lattice sq 0.01\n"
            "region box block 0 100 0 6 -0.5 0.5\n"
            "create_box 1 box\n"
            "create_atoms 1 box\n"
            "mass 1 1e-5\n"
            "set group all density 0.1 e 1\n"
            "region right block 49.5 EDGE EDGE EDGE EDGE EDGE\n"
            "set region right e 2\n"
            "pair_style sph lucy 0.01 heatConduction 1e-4\n"
            "pair_coeff * *\n"
            "fix 1 all nve/sph/stationary\n"
            "timestep 0.025\n"
            "thermo 0\n"
            "run 160\n"));
  const Particles& P = t.session().system().particles;
  const double spread = 2.0 * std::sqrt(1e-4 * 4.0);
  double error = 0.0, total = 0.0, totalBefore = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    const double exact = 1.5 + 0.5 * std::erf((P.x[i][0] - 0.495) / spread);
    error += std::abs(P.e[i] - exact);
    total += P.mass[i] * P.e[i];
    totalBefore += P.mass[i] * (P.x[i][0] > 0.495 ? 2.0 : 1.0);
  }
  error /= static_cast<double>(P.owned());
  // Measured: 0.00026, the mean error over a step of 1.
  CHECK(error < 5e-4);
  CHECK(std::abs(total - totalBefore) < 1e-12 * totalBefore);
}

TEST_CASE("the conduction condition h^2/(8 D) limits the time step", "[physics][heat]") {
  TestSession t;
  const auto error = t.run(
      "dimension 2\n"
      "lattice sq 0.01\n"
      "region box block 0 10 0 6 -0.5 0.5\n"
      "create_box 1 box\n"
      "create_atoms 1 box\n"
      "mass 1 1e-5\n"
      "set group all density 0.1 e 1\n"
      "pair_style sph lucy 0.01 heatConduction 1e-4\n"
      "pair_coeff * *\n"
      "fix 1 all nve/sph/stationary\n"
      "fix guard all check/timestep/sph 1 1\n"
      "timestep 0.2\n"
      "run 10\n");
  REQUIRE(error);
  INFO(*error);
  CHECK(error->find("step 0: time step 0.2 s is above the stability limit 0.125 s set by the "
                    "conduction condition h^2/(8 D) (fix guard check/timestep/sph)") !=
        std::string::npos);
}

TEST_CASE("pair_style sph/heatconduction takes LAMMPS's pair_coeff I J D h",
          "[commands][heat][lammps]") {
  const char* scene =
      "dimension 2\n"
      "lattice sq 0.01\n"
      "region box block 0 4 0 2 -0.5 0.5\n"
      "create_box 2 box\n"
      "create_atoms 1 box\n";
  TestSession t;
  REQUIRE_FALSE(t.run(std::string(scene) + "pair_style sph/heatconduction\n"
                                           "pair_coeff 1 1 1.0e-4 2.0e-2\n"
                                           "pair_coeff 1 2 1.0e-4 2.0e-2\n"));
  const System& s = t.session().system();
  REQUIRE(s.pair);
  CHECK(s.pair->kernel == KernelKind::Lucy);
  CHECK(s.pair->h == 0.01);
  REQUIRE(s.pair->heatConduction);
  CHECK(s.pair->heatConduction->diffusivity == 1e-4);
  CHECK(s.pair->heatConduction->lammpsForm);
  CHECK(s.pairInteracts(1, 2));
  CHECK_FALSE(s.pairInteracts(2, 2));
  CHECK(s.pair->describe() ==
        "lucy 0.01 heatConduction 0.0001 (LAMMPS sph/heatconduction: m e diffused)");

  CHECK(t.errorOf("pair_coeff 2 2 2e-4 2e-2") ==
        "ERROR: pair_coeff: sph keeps one diffusion coefficient D for all pairs of types: an "
        "earlier pair_coeff gave 0.0001, this one 0.0002 (in.test:1)");
  CHECK(t.errorOf("pair_coeff 2 2 1e-4 3e-2") ==
        "ERROR: pair_coeff: sph keeps one kernel support h for all pairs of types: an earlier "
        "pair_coeff gave 0.02, this one 0.03 (in.test:1)");
  CHECK(t.errorOf("pair_coeff 2 2 1e-4") ==
        "ERROR: pair_coeff: expected D h after I J (pair_coeff I J D h), got 1 argument "
        "(in.test:1)");
  CHECK(t.errorOf("pair_coeff 2 2 -1 2e-2") ==
        "ERROR: pair_coeff: expected D, the heat diffusion coefficient in m^2/s (> 0), got '-1' "
        "(in.test:1)");
  CHECK_FALSE(s.pairInteracts(2, 2));  // a refused pair_coeff changes nothing
  CHECK(t.errorOf("pair_style sph/heatconduction 1") ==
        "ERROR: pair_style sph/heatconduction: expected no arguments (the coefficients go to "
        "pair_coeff I J D h), got 1 argument (unexpected '1') (in.test:1)");
  // pair_style sph afterwards is sph's own again, with no coefficients after I J.
  REQUIRE_FALSE(t.run("pair_style sph lucy 0.01 heatConduction 1e-4\n"));
  CHECK(s.pairStyle == "sph");
  CHECK(s.pair->describe() == "lucy 0.01 heatConduction 0.0001");
  CHECK(t.errorOf("pair_coeff 1 1 1e-4 2e-2").find("takes no coefficients") != std::string::npos);
}
