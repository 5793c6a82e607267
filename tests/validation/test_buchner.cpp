// Validation and hard case 7 (violent impact): Buchner's dam break
// (share/validation/buchner/buchner.sph) at N = 20 particles per depth, to T = 8: the
// impact on the far wall, the run-up, the overturning wave and its plunge. Measured on this
// code at N = 20: the gauge's mean |p - p_exp| over 2.4 <= T <= 7.3 is 0.25 rho0 g H, the
// impact (p > 0.2) at T = 2.60 against 2.51, the plateau (3.5 <= T <= 5) 0.46 against 0.54.
// The run must stay finite with every particle inside the tank, the density near rho0 and
// the kinetic energy below what the fall of the centre of mass can give (0.5 M g H). With
// walls of the water's pressure (fix sph/wall/adami, the gauge on the wall's particles) the
// error halves.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "reference_table.h"
#include "validation_run.h"

using namespace sph;
using sph::test::ValidationRun;

namespace {
// Under AddressSanitizer the scene runs to T = 3, through the impact, and only its stability
// and the impact's time are checked (the Release suite checks the gauge to T = 8).
constexpr double kEnd = test::kSanitized ? 3.0 : 8.0;

struct GaugeMetrics {
  double meanError, impact, plateau;  // the first and last NaN when the run ends at T = 3
};

// Runs the case at N = 20 with `settings` to T = kEnd, checks that it stayed stable and returns
// the gauge's metrics against the experiment.
GaugeMetrics runBuchner(const std::string& settings) {
  ValidationRun run("buchner", std::string("variable N index 20\n") +
                                   (test::kSanitized ? "variable T_end index 3\n" : "") + settings);
  const std::string& out = run.out();
  INFO(run.error().value_or(""));
  REQUIRE_FALSE(run.error());
  std::vector<double> T, p, ke;
  {
    std::ifstream in(out + "/pressure.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      double a = 0, b = 0, c = 0;
      row >> a >> b >> c;
      T.push_back(a), p.push_back(b), ke.push_back(c);
    }
  }
  REQUIRE(T.size() > 85 * kEnd);
  CHECK(T.back() == Approx(kEnd).margin(0.01));

  // Stability: every particle finite and inside the tank, density near rho0, energy bounded.
  const System& s = run.system();
  const Particles& P = s.particles;
  const double H = 0.6, dx = H / 20, length = std::round(5.366 * 20) * dx;
  CHECK(s.lostParticles == 0);
  double rhoMin = 1e300, rhoMax = 0;
  size_t outside = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.type[i] != 1) continue;
    const Vec3& x = P.x[i];
    // Not past the first layer of wall particles, half a spacing outside the tank.
    if (!(x.x() > -0.5 * dx && x.x() < length + 0.5 * dx && x.y() > -0.5 * dx)) ++outside;
    rhoMin = std::min(rhoMin, P.rho[i]), rhoMax = std::max(rhoMax, P.rho[i]);
  }
  CHECK(outside == 0);
  CHECK(rhoMin > 950);
  CHECK(rhoMax < 1100);
  CHECK(*std::max_element(ke.begin(), ke.end()) < 0.5);

  // The gauge against the experiment, averaged over +-0.05 in T as the checker does.
  auto averaged = [&](double at) {
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < T.size(); ++i) {
      if (std::abs(T[i] - at) <= 0.05) sum += p[i], ++n;
    }
    return sum / n;
  };
  double impact = 0;
  for (size_t i = 0; i < T.size() && impact == 0; ++i) {
    if (T[i] > 1 && averaged(T[i]) > 0.2) impact = T[i];
  }
  if (test::kSanitized) return {std::nan(""), impact, std::nan("")};
  const test::ReferenceTable exp(SPH_SOURCE_DIR
                                 "/share/reference/dambreak2d_pressure_buchner2002_P1.csv");
  const auto& te = exp.column("T_t_sqrt_g_over_H");
  const auto& pe = exp.column("p_over_rho_g_H");
  double meanError = 0;
  int compared = 0;
  for (size_t i = 0; i < te.size(); ++i) {
    if (te[i] < 2.4 || te[i] > 7.3) continue;
    meanError += std::abs(averaged(te[i]) - pe[i]), ++compared;
  }
  meanError /= compared;
  double plateau = 0;
  int plateauSamples = 0;
  for (size_t i = 0; i < T.size(); ++i) {
    if (T[i] >= 3.5 && T[i] <= 5.0) plateau += p[i], ++plateauSamples;
  }
  plateau /= plateauSamples;
  CHECK(compared > 50);
  return {meanError, impact, plateau};
}
}  // namespace

TEST_CASE("Buchner dam break: wall pressure, and stability through the impact at N = 20",
          "[validation][buchner][hard]") {
  const GaugeMetrics m = runBuchner("");
  INFO("mean |p - p_exp| " << m.meanError << ", impact at T = " << m.impact << ", plateau "
                           << m.plateau);
  CHECK(std::abs(m.impact - 2.51) < 0.15);
  if (test::kSanitized) return;
  CHECK(m.meanError < 0.29);
  CHECK(std::abs(m.plateau - 0.543) < 0.13);
}

TEST_CASE("Buchner dam break with walls of the fluid's pressure (Adami et al. 2012) at N = 20",
          "[validation][buchner][walls]") {
  // Measured: mean |p - p_exp| 0.124 (0.253 with the walls' own continuity density), impact
  // at T = 2.58, plateau 0.493 (0.455): within 10 % of the experiment's 0.543.
  const GaugeMetrics m = runBuchner("variable wall index adami\n");
  INFO("mean |p - p_exp| " << m.meanError << ", impact at T = " << m.impact << ", plateau "
                           << m.plateau);
  CHECK(std::abs(m.impact - 2.51) < 0.15);
  if (test::kSanitized) return;
  CHECK(m.meanError < 0.15);
  CHECK(std::abs(m.plateau - 0.543) < 0.054);
}
