// A small 2D hydrostatic tank: pressure within 3% of rho0 g (H - y) once it has settled.
#include <fmt/format.h>

#include <catch2/catch.hpp>

#include "../commands/test_session.h"
#include "scene_builder.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("a hydrostatic tank has p = rho0 g (H - y) within 3%", "[physics][hydrostatic]") {
  TestSession t;
  System& s = t.session().system();
  const double dx = 0.002, H = 40 * dx, W = 20 * dx, layers = 3 * dx;
  test::makeBox(s, 2, Vec3(-layers - dx, -layers - dx, -1), Vec3(W + layers + dx, 2 * H, 1),
                BoundaryKind::Fixed);
  // Walls: three layers of stationary particles around the bottom and sides (type 2).
  test::fillLattice(s, Vec3(-layers, -layers, 0), Vec3(W + layers, 0, 0), dx, 1000.0, 2);
  test::fillLattice(s, Vec3(-layers, 0, 0), Vec3(0, 1.5 * H, 0), dx, 1000.0, 2);
  test::fillLattice(s, Vec3(W, 0, 0), Vec3(W + layers, 1.5 * H, 0), dx, 1000.0, 2);
  const size_t walls = s.particles.owned();  // the first ones, before any run
  test::fillLattice(s, Vec3::Zero(), Vec3(W, H, 0), dx, 1000.0, 1);
  const auto fluid = s.groups.define("fluid");
  const auto wall = s.groups.define("wall");
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    s.particles.groupMask[i] |= i < walls ? *wall : *fluid;
  }
  // c0 = 10 sqrt(g H) = 17.7 m/s; B = c0^2 rho0 / 7.
  const double g = 9.81, c0 = 10 * std::sqrt(g * H), B = c0 * c0 * 1000 / 7;
  // Start from the hydrostatic density of the Tait fluid, rho = rho0 (1 + rho0 g (H-y)/B)^(1/7)
  // (walls included, as if the fluid continued into them), as scenes usually do: the test is
  // whether the engine keeps the tank at rest with the right pressure.
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    const double depth = std::max(0.0, H - s.particles.x[i].y());
    s.particles.rho[i] = 1000.0 * std::pow(1 + 1000.0 * g * depth / B, 1.0 / 7.0);
    s.particles.mass[i] = s.particles.rho[i] * dx * dx;
  }
  const std::string script = fmt::format(
      "pair_style sph wendland {h} artVisc 0.1 0 {c0} {eta2}\n"
      "fix eos all sph/pressure Tait {B} 1000 7\n"
      "fix rho all sph/density/continuity\n"
      "fix move fluid nve/sph\nfix wall wall nve/sph/stationary\n"
      "fix g fluid gravity {g} vector 0 -1 0\n"
      "timestep {dt}\nthermo 0\nrun 6000\n",
      fmt::arg("h", 1.3 * dx), fmt::arg("c0", c0), fmt::arg("eta2", 0.01 * 1.69 * dx * dx),
      fmt::arg("B", B), fmt::arg("g", g), fmt::arg("dt", 0.2 * 1.3 * dx / c0));
  REQUIRE_FALSE(t.run(script));
  // Compare the mean pressure of each row (2 dx high, away from the side walls) with the
  // hydrostatic pressure at the row's mean height, from the bottom to a quarter below the top.
  // (Particles are reordered by cell at each neighbour-list build: select by type.)
  double worst = 0.0;
  int samples = 0;
  for (double y0 = 0.0; y0 < 0.75 * H; y0 += 2 * dx) {
    double pSum = 0.0, ySum = 0.0;
    int n = 0;
    for (size_t i = 0; i < s.particles.owned(); ++i) {
      const Vec3& x = s.particles.x[i];
      if (s.particles.type[i] != 1 || x.y() < y0 || x.y() >= y0 + 2 * dx || x.x() < 4 * dx ||
          x.x() > W - 4 * dx) {
        continue;
      }
      pSum += s.particles.p[i], ySum += x.y(), ++n;
    }
    REQUIRE(n > 10);
    const double expected = 1000.0 * g * (H - ySum / n);
    worst = std::max(worst, std::abs(pSum / n - expected) / expected);
    samples += n;
  }
  INFO("worst relative row-mean pressure error " << worst << " over " << samples << " particles");
  REQUIRE(samples > 200);
  CHECK(worst < 0.03);
}
