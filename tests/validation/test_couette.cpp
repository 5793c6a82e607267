// Validation: start-up Couette flow (share/validation/couette/couette.sph; Morris, Fox & Zhu
// 1997) at N = 20 spacings across the channel, cubic spline, h = 1.3 dx, against the series
// solution: L2 relative velocity error over the fluid particles (as share/validation/couette/check
// computes it) at t = 0.0225, 0.045, 0.1125 s and at steady state (t = 1 s). Bounds set from
// measurements of this code (about 12 % above them):
//   wall half (walls half a spacing outside the fluid): 0.141 0.100 0.0629, steady 0.0262
//   wall layer (first wall layer on the wall): 0.0179 0.0119 0.00721, steady 0.00258
//   wall layer, Lucy's kernel (LAMMPS's): 0.0270 0.0184 0.0115, steady 0.00439
// The upper plate's particles (nve/sph/stationary) must keep the vx = V0 = 2.5e-5 m/s they were
// given.
#include <algorithm>
#include <catch2/catch.hpp>

#include "morris_startup.h"

using namespace sph;

namespace {

struct Measured : test::MorrisStartUp {
  double plateMin, plateMax;
};

// The upper walls (type 2, y > L) are the moving plate.
Measured runCouette(const std::string& wall, const std::string& kernel = "") {
  double plateMin = 1.0, plateMax = -1.0;
  const test::MorrisStartUp m = test::runMorrisStartUp(
      "couette", wall,
      [&](const Particles& P) {
        for (size_t i = 0; i < P.owned(); ++i) {
          if (P.type[i] == 1 || P.x[i].y() <= 0.5 * test::MorrisSeries::kL) continue;
          plateMin = std::min(plateMin, P.v[i].x());
          plateMax = std::max(plateMax, P.v[i].x());
        }
      },
      kernel);
  return {m, plateMin, plateMax};
}

}  // namespace

TEST_CASE("Couette start-up at N = 20, walls half a spacing outside the fluid",
          "[validation][couette]") {
  const Measured m = runCouette("half");
  INFO("errors " << m.err0225 << " " << m.err045 << " " << m.err1125 << " steady " << m.steady);
  CHECK(m.plateMin == 2.5e-5);
  CHECK(m.plateMax == 2.5e-5);
  CHECK(m.err0225 < 0.158);
  CHECK(m.err045 < 0.112);
  CHECK(m.err1125 < 0.0705);
  CHECK(m.steady < 0.0293);
}

TEST_CASE("Couette start-up at N = 20, first wall layer on the wall", "[validation][couette]") {
  const Measured m = runCouette("layer");
  INFO("errors " << m.err0225 << " " << m.err045 << " " << m.err1125 << " steady " << m.steady);
  CHECK(m.plateMin == 2.5e-5);
  CHECK(m.plateMax == 2.5e-5);
  CHECK(m.err0225 < 0.0201);
  CHECK(m.err045 < 0.0134);
  CHECK(m.err1125 < 0.0081);
  CHECK(m.steady < 0.0029);
}

TEST_CASE("Couette start-up at N = 20 with Lucy's kernel (LAMMPS's), first wall layer on the wall",
          "[validation][couette]") {
  const Measured m = runCouette("layer", "lucy");
  INFO("errors " << m.err0225 << " " << m.err045 << " " << m.err1125 << " steady " << m.steady);
  CHECK(m.plateMin == 2.5e-5);
  CHECK(m.plateMax == 2.5e-5);
  CHECK(m.err0225 < 0.0303);
  CHECK(m.err045 < 0.0207);
  CHECK(m.err1125 < 0.0129);
  CHECK(m.steady < 0.0049);
}
