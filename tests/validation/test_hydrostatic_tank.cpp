// Validation: the hydrostatic tank (share/validation/hydrostatic/hydrostatic.sph: H = W = 1 m,
// Wendland h = 2 dx, c0 = 10 sqrt(g H), started from the Tait hydrostatic density), with the
// metrics of share/validation/hydrostatic/check. Measured on this code:
//   N = 20, 10 t_ref: worst row-mean error against rho0 g (H - y) 0.572 %, against the
//   compressible Tait column that carries the water's weight 0.358 %.
//   N = 10, 100 t_ref (hard case 9): 0.750 % and 0.479 % at the end; KE/(M g H) decays
//   exponentially (x0.2 per 10 t_ref): 1.21e-14 at 50 t_ref (the floor, the largest value of
//   the second half), 2.45e-18 at 100 t_ref; density 0.99922 .. 1.0121 rho0; no particle lost.
//   (N = 40: 0.58 % and 0.12 %; with h = 1.3 dx the kernel's lattice sum makes it ~4 %, with
//   the water started at rho0 a frozen row-to-row zigzag ~9 %.)
// With delta-SPH (delta = 0.1), N = 20, 10 t_ref: Molteni & Colagrossi's form diffuses the
// column's own density gradient, the water sinks by 0.45 dx at the bottom and the error is
// 7.8 % (8.3 % against the Tait column); with the hydrostatic correction (Fourtakas et al.
// 2019) 0.64 % and 0.31 %, the bottom within 0.001 dx. From a uniform start at h = 1.3 dx,
// as LAMMPS scenes are written, the error against the Tait column is 4.6 % without diffusion
// and 0.81 % with the corrected one.
// The bounds add 15 % to these; a broken wall, gradient or EOS misses them by far.
#include <fmt/format.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "validation_run.h"

using namespace sph;
using sph::test::ValidationRun;

namespace {
constexpr double H = 1.0, W = 1.0, g = 9.81, rho0 = 1000.0;

struct Tank {
  double error = 0, errorExact = 0;  // worst row-mean relative pressure errors
  double wallError = 0;              // the same for the bottom wall's rows
  double slope = 0;                  // -dp/dy / (rho0 g), the line through those rows' means
  double bottomError = 0, bottomErrorExact = 0;  // the lowest water row's errors
  double keFloor = 0, keEnd = 0, tEnd = 0;
  double rhoMin = 1e300, rhoMax = 0;
  size_t water = 0;
  std::int64_t lost = 0;
};

// Runs hydrostatic.sph at N for TEND t_ref, with the diffusion, start and h/dx given, and
// measures as the checker does.
Tank runTank(int n, double tend, const std::string& diffusion = "none",
             const std::string& start = "hydrostatic", double hdx = 2.0,
             const std::string& wall = "dynamic", const std::string& kgc = "no") {
  ValidationRun run("hydrostatic",
                    fmt::format("variable N index {}\nvariable tend index {}\n"
                                "variable diffusion index {}\nvariable start index {}\n"
                                "variable hdx index {}\nvariable wall index {}\n"
                                "variable kgc index {}\n",
                                n, tend, diffusion, start, hdx, wall, kgc));
  const std::string& out = run.out();
  INFO(run.error().value_or(""));
  REQUIRE_FALSE(run.error());
  Tank tank;
  std::vector<std::pair<double, double>> ke;  // (t/t_ref, KE/(M g H))
  {
    std::ifstream in(out + "/ke.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      double step, time, k;
      row >> step >> time >> k;
      ke.emplace_back(time, k);
    }
  }
  REQUIRE(ke.size() > 100);
  tank.tEnd = ke.back().first, tank.keEnd = ke.back().second;
  for (const auto& [time, k] : ke) {
    if (time >= 0.5 * tank.tEnd) tank.keFloor = std::max(tank.keFloor, k);
  }

  const System& s = run.system();
  const Particles& P = s.particles;
  const double dx = H / n, h = hdx * dx;
  const double c0 = 10 * std::sqrt(g * H), B = c0 * c0 * rho0 / 7;
  double waterMass = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    tank.rhoMin = std::min(tank.rhoMin, P.rho[i] / rho0);
    tank.rhoMax = std::max(tank.rhoMax, P.rho[i] / rho0);
    if (P.type[i] == 1) waterMass += P.mass[i], ++tank.water;
  }
  // The Tait column at rest that carries the weight pb: dp/dy = -rho(p) g.
  const double pb = g * waterMass / W;
  const auto exact = [&](double y) {
    return B * (std::pow(std::pow(1 + pb / B, 6.0 / 7) - 6 * rho0 * g * y / (7 * B), 7.0 / 6) - 1);
  };
  // Rows j = floor(y/dx) of water particles at least 2h from the side walls; rows whose mean
  // depth is at least max(H/4, 2h). (Particles are reordered at list builds: select by type.)
  std::map<int, std::array<double, 3>> rows, wallRows;  // j -> (sum p, sum y, count)
  for (size_t i = 0; i < P.owned(); ++i) {
    const Vec3& x = P.x[i];
    if (x.x() < 2 * h || x.x() > W - 2 * h || (P.type[i] == 2 && x.y() > 0)) continue;
    auto& r = (P.type[i] == 1 ? rows : wallRows)[static_cast<int>(std::floor(x.y() / dx))];
    r[0] += P.p[i], r[1] += x.y(), r[2] += 1;
  }
  for (const auto& [j, r] : wallRows) {
    const double p = r[0] / r[2], y = r[1] / r[2];
    tank.wallError = std::max(tank.wallError, std::abs(p / (rho0 * g * (H - y)) - 1));
  }
  REQUIRE(wallRows.size() == 3);
  int used = 0;
  double sy = 0, sp = 0, syy = 0, syp = 0;
  for (const auto& [j, r] : rows) {
    const double p = r[0] / r[2], y = r[1] / r[2];
    if (H - y < std::max(0.25 * H, 2 * h)) continue;
    tank.error = std::max(tank.error, std::abs(p - rho0 * g * (H - y)) / (rho0 * g * (H - y)));
    tank.errorExact = std::max(tank.errorExact, std::abs(p - exact(y)) / exact(y));
    sy += y, sp += p, syy += y * y, syp += y * p;
    ++used;
  }
  REQUIRE(used >= n / 2);
  tank.slope = -(used * syp - sy * sp) / (used * syy - sy * sy) / (rho0 * g);
  {
    const auto& r = rows.begin()->second;  // the lowest row
    const double p = r[0] / r[2], y = r[1] / r[2];
    tank.bottomError = std::abs(p - rho0 * g * (H - y)) / (rho0 * g * (H - y));
    tank.bottomErrorExact = std::abs(p - exact(y)) / exact(y);
  }
  tank.lost = s.lostParticles;
  return tank;
}
}  // namespace

TEST_CASE("Hydrostatic tank: pressure against rho0 g (H - y) at N = 20 after 10 t_ref",
          "[validation][hydrostatic]") {
  const Tank tank = runTank(20, 10);
  INFO("error " << tank.error << ", against the Tait column " << tank.errorExact << ", KE floor "
                << tank.keFloor);
  CHECK(tank.tEnd == Approx(10.0));
  CHECK(tank.water == 400);
  CHECK(tank.lost == 0);
  CHECK(tank.error < 0.0066);
  CHECK(tank.errorExact < 0.0041);
}

TEST_CASE("Hydrostatic tank with walls of the water's pressure (Adami et al. 2012) at N = 20",
          "[validation][hydrostatic][walls]") {
  // Under AddressSanitizer the adami walls alone for 5.5 t_ref, and only that nothing is lost.
  if (test::kSanitized) {
    CHECK(runTank(20, 5.5, "none", "hydrostatic", 2.0, "adami").lost == 0);
    return;
  }
  const Tank dynamic = runTank(20, 10);
  const Tank adami = runTank(20, 10, "none", "hydrostatic", 2.0, "adami");
  INFO("bottom wall rows: " << dynamic.wallError << " (own continuity density), " << adami.wallError
                            << " (extrapolated); water " << adami.error
                            << " (against the Tait column " << adami.errorExact << ")");
  CHECK(adami.lost == 0);
  CHECK(adami.wallError < 0.0085);
  CHECK(dynamic.wallError < 0.0085);
  CHECK(adami.error < 0.029);
}

TEST_CASE("Hydrostatic tank for 100 t_ref at N = 10: KE floor, no loss, density, pressure",
          "[validation][hydrostatic]") {
  const Tank tank = runTank(10, 100);
  INFO("error " << tank.error << ", against the Tait column " << tank.errorExact << ", KE floor "
                << tank.keFloor << ", KE at the end " << tank.keEnd << ", density " << tank.rhoMin
                << " .. " << tank.rhoMax);
  CHECK(tank.tEnd == Approx(100.0));
  CHECK(tank.water == 100);
  CHECK(tank.lost == 0);
  CHECK(tank.keFloor < 1.4e-14);
  CHECK(tank.keEnd < 1e-3 * tank.keFloor);  // still decaying: no late-time growth
  CHECK(tank.rhoMin > 0.999);
  CHECK(tank.rhoMax < 1.0125);
  CHECK(tank.error < 0.0087);
  CHECK(tank.errorExact < 0.0056);
}

TEST_CASE("Hydrostatic tank with delta-SPH: the hydrostatic correction keeps the column at rest",
          "[validation][hydrostatic]") {
  // Under AddressSanitizer the corrected term alone for 5.5 t_ref, and only that nothing is lost.
  if (test::kSanitized) {
    CHECK(runTank(20, 5.5, "fourtakas").lost == 0);
    return;
  }
  const Tank molteni = runTank(20, 10, "molteni");
  const Tank fourtakas = runTank(20, 10, "fourtakas");
  INFO("Molteni: error " << molteni.error << ", against the Tait column " << molteni.errorExact
                         << "; Fourtakas: " << fourtakas.error << ", " << fourtakas.errorExact);
  CHECK(molteni.lost == 0);
  CHECK(fourtakas.lost == 0);
  // The uncorrected term moves the column: what the correction is for.
  CHECK(molteni.errorExact > 0.05);
  CHECK(fourtakas.error < 0.0074);
  CHECK(fourtakas.errorExact < 0.0036);
  CHECK(fourtakas.rhoMin > 0.994);
}

TEST_CASE("Hydrostatic tank from a uniform start at h = 1.3 dx settles with corrected delta-SPH",
          "[validation][hydrostatic]") {
  // Without diffusion this start leaves 4.6 % against the Tait column (see above).
  const Tank fourtakas = runTank(20, 10, "fourtakas", "uniform", 1.3);
  INFO("error " << fourtakas.error << ", against the Tait column " << fourtakas.errorExact);
  CHECK(fourtakas.errorExact < 0.0094);
  CHECK(fourtakas.error < 0.028);
  CHECK(fourtakas.lost == 0);
}

TEST_CASE("Hydrostatic tank at h = 1.3 dx with the kernel gradient correction",
          "[validation][hydrostatic][gradientCorrection]") {
  // From the hydrostatic start the correction removes the lattice sum's error: without it the
  // slope is 2.8 % steep and the bottom row 2.5 % high (2.2 % and 2.0 % against the Tait
  // column); with it, measured 0.57 % and 0.47 % (0.041 % and 0.0076 %).
  // Under AddressSanitizer one start, for 5.5 t_ref, and only that nothing is lost: the loops
  // are those of the full runs (the Release suite checks the pressures).
  if (test::kSanitized) {
    CHECK(runTank(20, 5.5, "fourtakas", "uniform", 1.3, "dynamic", "yes").lost == 0);
    return;
  }
  const Tank settled = runTank(20, 10, "fourtakas", "hydrostatic", 1.3, "dynamic", "yes");
  INFO("hydrostatic start: error " << settled.error << ", against the Tait column "
                                   << settled.errorExact << ", slope " << settled.slope
                                   << ", bottom row " << settled.bottomError << " ("
                                   << settled.bottomErrorExact << " against the Tait column)");
  CHECK(settled.lost == 0);
  CHECK(settled.error < 0.0054);
  CHECK(settled.errorExact < 0.0012);
  CHECK(std::abs(settled.slope - 1) < 0.0066);
  CHECK(settled.bottomErrorExact < 0.00009);
  // From a uniform start the water falls onto the walls, whose continuity densities keep the
  // impact: the bottom rows' spacing and volumes then differ from the lattice's, and the
  // symmetric pressure force's zeroth-order error (Σ_b V_b ∇W_ab ≠ 0 there), which the
  // correction does not remove, leaves the bottom row 1.4 % low (measured: error 2.86 %,
  // against the Tait column 1.37 %, slope 0.995, bottom row 1.39 %; without the correction
  // 2.40 %, 0.81 %, 1.017, 0.40 %).
  const Tank fallen = runTank(20, 10, "fourtakas", "uniform", 1.3, "dynamic", "yes");
  INFO("uniform start: error " << fallen.error << ", against the Tait column " << fallen.errorExact
                               << ", slope " << fallen.slope << ", bottom row "
                               << fallen.bottomError << " (" << fallen.bottomErrorExact
                               << " against the Tait column)");
  CHECK(fallen.lost == 0);
  CHECK(fallen.errorExact < 0.0157);
  CHECK(fallen.error < 0.0329);
  CHECK(std::abs(fallen.slope - 1) < 0.0061);
  CHECK(fallen.bottomError < 0.016);
}
