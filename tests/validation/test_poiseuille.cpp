// Validation: start-up Poiseuille flow (share/validation/poiseuille/poiseuille.sph; Morris, Fox &
// Zhu 1997) at N = 20 spacings across the channel, cubic spline, h = 1.3 dx, against the series
// solution: L2 relative velocity error over the fluid particles (as share/validation/poiseuille/
// check computes it) at t = 0.0225, 0.045, 0.1125 s and at steady state (t = 1 s). Bounds set
// from measurements of this code (about 12 % above them):
//   wall half (walls half a spacing outside the fluid): 0.0883 0.0864 0.0991, steady 0.158
//     (no-slip acts at the first wall layer: first order in dx, 0.078 at N = 40, 0.039 at N = 80)
//   wall layer (first wall layer on the wall): 0.00854 0.00844 0.00967, steady 0.0163
// and the peak velocity at steady state: 1.113 and 1.012 times F L^2/(8 nu) = 2.5e-5 m/s.
#include <algorithm>
#include <catch2/catch.hpp>

#include "morris_startup.h"

using namespace sph;

namespace {

struct Measured : test::MorrisStartUp {
  double peakRatio;
};

Measured runPoiseuille(const std::string& wall) {
  double peak = 0.0;
  const test::MorrisStartUp m = test::runMorrisStartUp("poiseuille", wall, [&](const Particles& P) {
    for (size_t i = 0; i < P.owned(); ++i) {
      if (P.type[i] == 1) peak = std::max(peak, P.v[i].x());
    }
  });
  return {m, peak / 2.5e-5};
}

}  // namespace

TEST_CASE("Poiseuille start-up at N = 20, walls half a spacing outside the fluid",
          "[validation][poiseuille]") {
  const Measured m = runPoiseuille("half");
  INFO("errors " << m.err0225 << " " << m.err045 << " " << m.err1125 << " steady " << m.steady
                 << ", peak " << m.peakRatio);
  CHECK(m.err0225 < 0.099);
  CHECK(m.err045 < 0.097);
  CHECK(m.err1125 < 0.111);
  CHECK(m.steady < 0.177);
  CHECK(m.peakRatio == Approx(1.113).margin(0.01));
}

TEST_CASE("Poiseuille start-up at N = 20, first wall layer on the wall",
          "[validation][poiseuille]") {
  const Measured m = runPoiseuille("layer");
  INFO("errors " << m.err0225 << " " << m.err045 << " " << m.err1125 << " steady " << m.steady
                 << ", peak " << m.peakRatio);
  CHECK(m.err0225 < 0.0096);
  CHECK(m.err045 < 0.0095);
  CHECK(m.err1125 < 0.0108);
  CHECK(m.steady < 0.0182);
  CHECK(m.peakRatio == Approx(1.012).margin(0.003));
}
