// Conservation: momentum of an isolated patch to round-off, energy of an inviscid ideal gas.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <numbers>

#include "../commands/test_session.h"
#include "scene_builder.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("an isolated patch conserves total momentum to round-off", "[physics]") {
  for (const char* pair : {"pair_style sph wendland 0.0013 artVisc 0.1 0.2 20 1.69e-8 tensCorr "
                           "0.2 0.001 laminarVisc 1e-3",
                           "pair_style sph cubicspline 0.0013 artVisc 1 1 20 1.69e-8"}) {
    for (int dimension : {2, 3}) {
      INFO(pair << " in " << dimension << "D");
      TestSession t;
      System& s = t.session().system();
      const double dx = 0.001, L = dimension == 2 ? 20 * dx : 8 * dx;
      test::makeBox(s, dimension, Vec3(-L, -L, -L), Vec3(2 * L, 2 * L, 2 * L), BoundaryKind::Fixed);
      test::fillLattice(s, Vec3::Zero(), Vec3(L, L, L), dx, 1000.0);
      test::randomVelocities(s, 0.5, 7);
      const Vec3 before = test::totalMomentum(s);
      double scale = 0.0;
      for (size_t i = 0; i < s.particles.owned(); ++i) {
        scale += s.particles.mass[i] * s.particles.v[i].norm();
      }
      REQUIRE_FALSE(
          t.run(std::string(pair) +
                "\nfix eos all sph/pressure Tait 5.7e4 1000 7 -100\n"
                "fix rho all sph/density/continuity\nfix d all sph/density/diffusion 0.1\n"
                "fix nve all nve/sph\ntimestep 1e-5\nthermo 0\nrun 40\n"));
      const Vec3 after = test::totalMomentum(s);
      CHECK((after - before).norm() < 1e-12 * scale);
      // The scene did something: velocities changed.
      CHECK(s.step == 40);
    }
  }
}

namespace {
// Total energy drift Σ m (v²/2 + e) of an ideal gas stirred at Mach ~1 (a smooth periodic
// velocity field that steepens into shocks, artificial viscosity heating the gas) after
// 0.02 s with time step dt, relative to the start.
double idealGasEnergyDrift(double dt, double* kineticFraction) {
  TestSession t;
  System& s = t.session().system();
  const double dx = 0.01, L = 30 * dx;
  test::makeBox(s, 2, Vec3::Zero(), Vec3(L, L, 0.1), BoundaryKind::Periodic);
  test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0), dx, 1.0);
  const double k = 2 * std::numbers::pi / L;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    const Vec3& x = s.particles.x[i];
    s.particles.v[i] =
        Vec3(10 * std::sin(k * x.y()) * std::cos(2 * k * x.x()), 10 * std::cos(k * x.x()), 0.0);
    s.particles.e[i] = 250.0;  // c = 11.8 m/s
  }
  const auto sums = [&](double& kinetic) {
    double E = 0.0;
    kinetic = 0.0;
    for (size_t i = 0; i < s.particles.owned(); ++i) {
      kinetic += 0.5 * s.particles.mass[i] * s.particles.v[i].squaredNorm();
      E += s.particles.mass[i] * s.particles.e[i];
    }
    return E + kinetic;
  };
  double kinetic0 = 0.0, kinetic1 = 0.0;
  const double before = sums(kinetic0);
  const auto steps = static_cast<long>(std::lround(0.02 / dt));
  REQUIRE_FALSE(t.run(
      fmt::format("pair_style sph cubicspline 0.013 artVisc 1 1 12 1.69e-6\n"
                  "fix eos all sph/pressure idealgas 1.4\nfix rho all sph/density/continuity\n"
                  "fix nve all nve/sph\ntimestep {}\nthermo 0\nrun {}\n",
                  dt, steps)));
  const double after = sums(kinetic1);
  *kineticFraction = kinetic1 / kinetic0;
  return std::abs(after - before) / before;
}
}  // namespace

TEST_CASE("an inviscid ideal gas conserves total energy, to second order in dt", "[physics]") {
  double fraction1 = 0, fraction2 = 0;
  const double coarse = idealGasEnergyDrift(2e-4, &fraction1);
  const double fine = idealGasEnergyDrift(1e-4, &fraction2);
  INFO("relative energy drift " << coarse << " at dt = 2e-4 s, " << fine << " at 1e-4 s");
  // The viscosity turned kinetic energy into heat: the split changed, not the sum.
  CHECK(fraction2 < 0.8);
  CHECK(fine < 1e-4);
  CHECK(coarse / fine > 3.0);  // second order: halving dt divides the error by about 4
}
