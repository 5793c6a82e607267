// Validation in 3D: Lobovsky et al.'s (2014) dam break (share/validation/lobovsky/lobovsky.sph),
// H = 0.3 m, a column 2H long in a tank 5.367H long and H/2 wide, at N = 10 particles per
// depth (dx = 30 mm, 5 across the width) to T = t sqrt(g/H) = 7: the impact on the far
// wall, the run-up and the plunge, three gauges on the far wall at mid-width, 3, 30 and 80 mm
// up (P1, P3, P4). The run must stay finite with nothing lost, the density near rho0 and the
// kinetic energy below what the fall of the centre of mass can give (0.5 M g H), and the
// gauges' mean |p - p_exp| (averaged over +-0.05 in T, 2.4 <= T <= 7, the mean of the three
// gauges) within about 15 % of what this code measured. With walls of the water's pressure
// every particle stays inside the tank; walls of their own continuity density go into
// tension where the water leaves them and pull films of water on the left and side walls
// into their first layers (measured at T = 7: 37 of the 1000 particles more than half a
// spacing outside the tank's faces, the deepest 1.17 spacings, at every N of the ladder up to
// 1.4 spacings), so that case checks that at most 45 do and none reaches the walls' third
// layer (2.5 spacings out). N = 10 is the smallest resolution with a width of several
// particles (5); a run takes 12 s (dynamic walls) and 14 s (adami) on one core, N = 15 35 to
// 70 s.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reference_table.h"
#include "validation_run.h"

using namespace sph;
using sph::test::ValidationRun;

namespace {
// Under AddressSanitizer a run to T = 7 takes about 4 minutes; there the scene runs through its
// first 0.3 in T only (the collapse, every 3D code path of the scene), with the stability
// checks, and the Release suite checks the gauges.
constexpr bool kFullRun = !test::kSanitized;
constexpr double kEnd = kFullRun ? 7.0 : 0.3;

struct LobovskyMetrics {
  double error;    // the mean over P1, P3, P4 of the mean |p - p_exp| over 2.4 <= T <= 7
  double after;    // the same over 3 <= T <= 7 (after the impact's spike)
  double impact1;  // the first T > 1 where the averaged P1 exceeds 0.2
};

// Runs the case at N = 10 with `settings`, checks that it stayed stable (at most
// `maxOutside` water particles more than half a spacing outside the tank's faces, none more
// than `maxDepth` spacings) and returns the gauges' metrics against the experiment.
// Without kFullRun, nullopt after the stability checks.
std::optional<LobovskyMetrics> runLobovsky(const std::string& settings, size_t maxOutside,
                                           double maxDepth) {
  ValidationRun run(
      "lobovsky", std::string("variable N index 10\n") +
                      (kFullRun ? "" : fmt::format("variable T_end index {}\n", kEnd)) + settings);
  const std::string& out = run.out();
  INFO(run.error().value_or(""));
  REQUIRE_FALSE(run.error());
  // Columns: T, p/(rho0 g H) at P1, P3, P4, KE/(M g H), zmax/H.
  std::vector<double> T, ke;
  std::vector<std::vector<double>> p(3);
  bool finite = true;
  {
    std::ifstream in(out + "/pressure.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      double t = 0, p1 = 0, p3 = 0, p4 = 0, k = 0;
      row >> t >> p1 >> p3 >> p4 >> k;
      for (double v : {t, p1, p3, p4, k}) finite = finite && std::isfinite(v);
      T.push_back(t), p[0].push_back(p1), p[1].push_back(p3), p[2].push_back(p4);
      ke.push_back(k);
    }
  }
  CHECK(finite);
  REQUIRE(T.size() > (kFullRun ? 1500 : 50));
  CHECK(T.back() == Approx(kEnd).margin(0.01));

  // Stability: every particle finite and inside the tank, density near rho0, energy bounded.
  const System& s = run.system();
  const Particles& P = s.particles;
  const int N = 10;
  const double dx = 0.3 / N;
  const double length = std::round(1.61 / dx) * dx, width = std::round(0.15 / dx) * dx;
  CHECK(s.lostParticles == 0);
  double rhoMin = 1e300, rhoMax = 0;
  size_t outside = 0, notFinite = 0, water = 0;
  double deepest = 0;  // the farthest a water particle is outside the tank's faces, in dx
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.type[i] != 1) continue;
    ++water;
    const Vec3 x = P.x[i];
    const Vec3 v = P.v[i];
    if (!(x.allFinite() && v.allFinite() && std::isfinite(P.rho[i]))) ++notFinite;
    const double depth = std::max({-x.x(), x.x() - length, -x.y(), x.y() - width, -x.z()}) / dx;
    // Past the first layer of wall particles, half a spacing outside the tank.
    if (depth > 0.5) ++outside;
    deepest = std::max(deepest, depth);
    rhoMin = std::min(rhoMin, P.rho[i]), rhoMax = std::max(rhoMax, P.rho[i]);
  }
  CHECK(water == size_t(2 * N * std::round(0.15 / dx) * N));  // 20 x 5 x 10: none lost
  CHECK(notFinite == 0);
  INFO("outside by more than 0.5 dx: " << outside << ", deepest " << deepest << " dx");
  CHECK(outside <= maxOutside);
  CHECK(deepest < maxDepth);
  CHECK(rhoMin > 950);
  CHECK(rhoMax < 1100);
  CHECK(*std::max_element(ke.begin(), ke.end()) < 0.5);
  if (!kFullRun) return std::nullopt;

  // The gauges against the experiment, averaged over +-0.05 in T as the checker does.
  auto averaged = [&](int gauge, double at) {
    double sum = 0;
    int n = 0;
    for (size_t i = 0; i < T.size(); ++i) {
      if (std::abs(T[i] - at) <= 0.05) sum += p[gauge][i], ++n;
    }
    return sum / n;
  };
  const char* names[3] = {"P1", "P3", "P4"};
  LobovskyMetrics m{0, 0, 0};
  for (int g = 0; g < 3; ++g) {
    const test::ReferenceTable exp(
        std::string(SPH_SOURCE_DIR "/share/reference/dambreak3d_pressure_lobovsky2014_") +
        names[g] + ".csv");
    const auto& te = exp.column("T_t_sqrt_g_over_H");
    const auto& pe = exp.column("p_over_rho_g_H");
    double error = 0, after = 0;
    int compared = 0, comparedAfter = 0;
    for (size_t i = 0; i < te.size(); ++i) {
      if (te[i] < 2.4 || te[i] > 7.0) continue;
      const double d = std::abs(averaged(g, te[i]) - pe[i]);
      error += d, ++compared;
      if (te[i] >= 3.0) after += d, ++comparedAfter;
    }
    CHECK(compared > 40);
    m.error += error / compared / 3;
    m.after += after / comparedAfter / 3;
  }
  for (size_t i = 0; i < T.size(); ++i) {
    if (T[i] > 1 && averaged(0, T[i]) > 0.2) {
      m.impact1 = T[i];
      break;
    }
  }
  return m;
}
}  // namespace

TEST_CASE("Lobovsky 3D dam break: wall pressures, and stability through the impact at N = 10",
          "[validation][lobovsky][3d][hard]") {
  // Measured: error 0.385, after the impact 0.170, P1's impact at T = 2.76 (the experiment
  // 2.43: the coarse front arrives late); 37 particles more than 0.5 dx into the walls, the
  // deepest 1.17 dx (the walls are 3 dx thick).
  const auto run = runLobovsky("", 45, 2.5);
  if (!run) return;  // the stability checks only (kFullRun)
  const LobovskyMetrics& m = *run;
  INFO("error " << m.error << ", after the impact " << m.after
                << ", impact at P1 T = " << m.impact1);
  CHECK(m.error < 0.44);
  CHECK(m.after < 0.195);
  CHECK(m.impact1 > 2.43);
  CHECK(m.impact1 < 2.9);
}

TEST_CASE("Lobovsky 3D dam break with walls of the water's pressure (Adami et al. 2012) at N = 10",
          "[validation][lobovsky][3d][walls]") {
  // Measured: error 0.380, after the impact 0.209, P1's impact at T = 2.77; every particle
  // inside the tank's faces at T = 7.
  const auto run = runLobovsky("variable wall index adami\n", 0, 0.5);
  if (!run) return;  // the stability checks only (kFullRun)
  const LobovskyMetrics& m = *run;
  INFO("error " << m.error << ", after the impact " << m.after
                << ", impact at P1 T = " << m.impact1);
  CHECK(m.error < 0.44);
  CHECK(m.after < 0.24);
  CHECK(m.impact1 > 2.43);
  CHECK(m.impact1 < 2.9);
}
