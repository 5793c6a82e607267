// Validation: the Taylor-Green vortex at Re = 100 (share/validation/taylor_green/taylor_green.sph)
// at N = 25 particles per side, Wendland kernel, h = 2 dx, summation density, c0 = 10 U,
// P0 = rho0 U^2, particle shifting on (the script's default, fix sph/shift A = 25), run to
// t = 2, against the exact decay exp(b t), b = -8 pi^2 / Re, of
// share/reference/taylor_green_2d_exact_decay.csv. Bounds are set from measurements of this
// code at N = 25: decay rate of vmax fitted over 0 <= t <= 2 off by 3.3 % (0.9 % at N = 50,
// 1.8 % at N = 100, meeting the goal of 2 % there; without shifting the lattice breaks
// up near t = 0.2 at the hyperbolic stagnation points and the error is 14.5 % at N = 25), the
// rate of (1/2) ln KE over t <= ln 2 / (2 pi) off by 4.8 % (1.0 % without shifting: a strong
// shift costs some accuracy at the start), and the L1 velocity error at t = 2 is 0.052 of the
// exact max speed (0.202 without shifting).
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include "reference_table.h"
#include "validation_run.h"

using namespace sph;
using sph::test::ValidationRun;

namespace {
struct Sample {
  double t, vmax, ke;
};

// Least-squares slope of y against t.
double slope(const std::vector<double>& t, const std::vector<double>& y) {
  double mt = 0.0, my = 0.0;
  for (size_t i = 0; i < t.size(); ++i) mt += t[i], my += y[i];
  mt /= static_cast<double>(t.size()), my /= static_cast<double>(t.size());
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    num += (t[i] - mt) * (y[i] - my), den += (t[i] - mt) * (t[i] - mt);
  return num / den;
}
}  // namespace

TEST_CASE("Taylor-Green vortex, Re = 100: decay rate and L1 velocity error at N = 25",
          "[validation][taylor_green]") {
  // Under AddressSanitizer to t = 0.5, with the early decay and the velocity error checked (the
  // decay rate over the whole run in the Release suite).
  const double tend = test::kSanitized ? 0.5 : 2.0;
  ValidationRun run("taylor_green",
                    fmt::format("variable N index 25\nvariable tend index {}\n", tend));
  const std::string& out = run.out();
  INFO(run.error().value_or(""));
  REQUIRE_FALSE(run.error());

  std::vector<Sample> samples;
  {
    std::ifstream in(out + "/decay.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      Sample s{};
      row >> s.t >> s.vmax >> s.ke;
      samples.push_back(s);
    }
  }
  CHECK(std::filesystem::exists(out + "/taylor_green.dump"));
  REQUIRE(samples.size() > 50);

  // The exact rate from the reference rows at Re = 100 (ln(vmax/U) = b t).
  const test::ReferenceTable exact(SPH_SOURCE_DIR
                                   "/share/reference/taylor_green_2d_exact_decay.csv");
  const auto& re = exact.column("Re");
  const auto& time = exact.column("t");
  const auto& speed = exact.column("max_speed_over_U=exp(bt)");
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < re.size(); ++i) {
    if (re[i] != 100.0 || time[i] == 0.0) continue;
    num += std::log(speed[i]) * time[i], den += time[i] * time[i];
  }
  const double b = num / den;
  REQUIRE(b == Approx(-8.0 * std::numbers::pi * std::numbers::pi / 100.0).epsilon(1e-5));

  std::vector<double> ts, lnv, ts_early, lnke_early;
  for (const Sample& s : samples) {
    ts.push_back(s.t), lnv.push_back(std::log(s.vmax));
    if (s.t <= std::log(2.0) / (2.0 * std::numbers::pi) + 1e-12) {
      ts_early.push_back(s.t), lnke_early.push_back(0.5 * std::log(s.ke));
    }
  }
  REQUIRE(ts_early.size() >= 3);
  const double rateError = std::abs(slope(ts, lnv) - b) / std::abs(b);
  const double earlyError = std::abs(slope(ts_early, lnke_early) - b) / std::abs(b);

  const System& system = run.system();
  const Particles& P = system.particles;
  const double amp = std::exp(b * system.time), k = 2.0 * std::numbers::pi;
  double l1 = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    const double x = P.x[i].x(), y = P.x[i].y();
    const double ux = -amp * std::cos(k * x) * std::sin(k * y);
    const double uy = amp * std::sin(k * x) * std::cos(k * y);
    l1 += std::hypot(P.v[i].x() - ux, P.v[i].y() - uy);
  }
  l1 /= static_cast<double>(P.owned()) * amp;

  INFO("decay-rate error " << rateError << ", early KE rate error " << earlyError << ", L1_u " << l1
                           << " at t = " << system.time);
  CHECK(P.owned() == 625);
  CHECK(system.time == Approx(tend).margin(1e-3));
  CHECK(earlyError < 0.056);
  CHECK(l1 < 0.06);
  if (test::kSanitized) return;
  CHECK(rateError < 0.04);
}
