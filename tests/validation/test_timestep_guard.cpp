// Validation (hard case 10): the time step (share/validation/timestep/timestep.sph, a small dam
// break at N = 20 particles per column width to T = t sqrt(2g/a) = 4, past the surge's impact on
// the far wall). Measured on this code at N = 20:
//   fix dt/sph 0.25: completes (2900 steps, dt from 0.161 to 0.25 h/c0), density 0.881 ..
//   1.158 rho0 over the run (the impact on the far wall), nothing lost;
//   a fixed step of 0.25 to 0.44 h/c0 also completes, 0.45 h/c0 and above blow up:
//   check/timestep/sph's limit, 0.4 h/c0 against the state at rest, refuses them at step 0
//   and warns about 0.3 (75 % of it, above the scene's FRACTION 0.7), which completes; without
//   the guard the density check stops a fixed step 3x the adaptive one (0.75 h/c0) at step 41;
//   3 h/c0 is refused at step 0.
// Each stop is an error naming the step, the particle and the quantity, with the last good
// state kept (finite, density inside [0.5, 2] rho0): never a silent NaN.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "text_search.h"
#include "validation_run.h"

using namespace sph;
using sph::test::ValidationRun;

namespace {
struct Outcome {
  std::optional<std::string> error;
  std::string warnings;
  double time = 0, rhoMin = 1e300, rhoMax = 0;                        // at the end
  double runRhoMin = 1e300, runRhoMax = 0, dtMin = 1e300, dtMax = 0;  // over history.txt
  std::int64_t step = 0, lost = 0;
  bool finite = true;
};

Outcome runTimestep(const std::string& vars) {
  ValidationRun run("timestep", "variable N index 20\n" + vars);
  const std::string& out = run.out();
  Outcome o;
  o.error = run.error();
  o.warnings = run.session().errors();
  {
    // history.txt every 10 steps: step time dt T Z KE rhomin rhomax.
    std::ifstream in(out + "/history.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      double v[8];
      for (double& x : v) row >> x;
      o.dtMin = std::min(o.dtMin, v[2]), o.dtMax = std::max(o.dtMax, v[2]);
      o.runRhoMin = std::min(o.runRhoMin, v[6]), o.runRhoMax = std::max(o.runRhoMax, v[7]);
    }
  }
  const System& s = run.system();
  o.time = s.time, o.step = s.step, o.lost = s.lostParticles;
  const Particles& P = s.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    o.finite = o.finite && P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]);
    o.rhoMin = std::min(o.rhoMin, P.rho[i]), o.rhoMax = std::max(o.rhoMax, P.rho[i]);
  }
  return o;
}

// The step number an error or warning names: "step N: ...".
std::int64_t namedStep(const std::string& text, const std::string& after) {
  const auto m = sphtest::searchPattern(text, after + "step ([0-9]+): ");
  REQUIRE(m);
  return std::stoll((*m)[1]);
}
}  // namespace

TEST_CASE("Time step: fix dt/sph keeps a dam break stable to T = 4", "[validation][timestep]") {
  const Outcome o = runTimestep("");
  INFO(o.error.value_or("") << o.warnings);
  REQUIRE_FALSE(o.error);
  CHECK(o.warnings.empty());
  const double tEnd = 4.0 / std::sqrt(2 * 9.81 / 0.1);
  CHECK(o.time >= tEnd);
  CHECK(o.lost == 0);
  CHECK(o.finite);
  INFO("density " << o.runRhoMin << " .. " << o.runRhoMax << " over the run, dt " << o.dtMin
                  << " .. " << o.dtMax << " s, " << o.step << " steps");
  const double hOverC0 = 1.3 * 0.1 / 20 / (10 * std::sqrt(2 * 9.81 * 0.1));
  CHECK(o.dtMax == Approx(0.25 * hOverC0).epsilon(1e-4));  // CFL 0.25 at rest
  CHECK(o.dtMin < 0.2 * hOverC0);                          // measured 0.161: it adapted
  CHECK(o.runRhoMax < 1182);  // measured 1158 at the impact on the far wall
  CHECK(o.runRhoMin > 863);   // measured 881 (walls included)
  CHECK(o.step < 3400);       // measured 2900
}

TEST_CASE("Time step: a fixed step that would blow up is refused at step 0",
          "[validation][timestep]") {
  // 0.45 h/c0 blows up without the guard (at step 1104); the integrator's limit is 0.4 h/c0.
  const Outcome o = runTimestep("variable mode index fixed\nvariable cfl index 0.45\n");
  REQUIRE(o.error);
  INFO(*o.error);
  CHECK(o.error->find("step 0: time step 0.000208822 s is above the stability limit 0.00018562 s "
                      "set by the integrator's limit 0.4 h/c0 at rest (c0 = 14.0071 m/s) (fix "
                      "guard check/timestep/sph)") != std::string::npos);
  CHECK(o.step == 0);
  CHECK(o.finite);
}

TEST_CASE("Time step: a fixed step below the limit is warned about above FRACTION and runs",
          "[validation][timestep]") {
  // Through the impact on the far wall, where c + |v| rises from 14.0 to 21.1 m/s for a while.
  const Outcome o = runTimestep("variable mode index fixed\nvariable cfl index 0.3\n");
  INFO(o.error.value_or("") << "\n" << o.warnings);
  REQUIRE_FALSE(o.error);
  CHECK(o.warnings.find("WARNING: step 0: time step 0.000139215 s is 75% of the stability limit "
                        "0.00018562 s set by the integrator's limit 0.4 h/c0 at rest (c0 = "
                        "14.0071 m/s) (fix guard warns above 70%)") != std::string::npos);
  CHECK(o.time >= 4.0 / std::sqrt(2 * 9.81 / 0.1));
  CHECK(o.lost == 0);
  CHECK(o.finite);
}

TEST_CASE("Time step: without the guard the density check stops a 3x too large step",
          "[validation][timestep]") {
  const Outcome o =
      runTimestep("variable mode index fixed\nvariable cfl index 0.75\nvariable guard index 0\n");
  REQUIRE(o.error);
  INFO(*o.error);
  CHECK(sphtest::searchPattern(
      *o.error,
      "step [0-9]+: particle [0-9]+ has density [0-9.]+ kg/m\\^3, outside \\[500, "
      "2000\\] \\(fix eos sph/pressure Tait .*\\); reduce the time step or raise the "
      "sound speed"));
  const std::int64_t step = namedStep(*o.error, "");
  CHECK(step > 0);
  CHECK(step <= 50);  // measured 41
  CHECK(o.finite);
  CHECK(o.rhoMin >= 500);
  CHECK(o.rhoMax <= 2000);
}

TEST_CASE("Time step: a fixed step 3x the stability limit is refused at step 0",
          "[validation][timestep]") {
  const Outcome o = runTimestep("variable mode index fixed\nvariable cfl index 3\n");
  REQUIRE(o.error);
  INFO(*o.error);
  CHECK(o.error->find("step 0: time step 0.00139215 s is above the stability limit 0.00018562 s "
                      "set by the integrator's limit 0.4 h/c0 at rest (c0 = 14.0071 m/s) (fix "
                      "guard check/timestep/sph)") != std::string::npos);
  CHECK(o.step == 0);
  CHECK(o.finite);
}
