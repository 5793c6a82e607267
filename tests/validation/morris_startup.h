#pragma once
// Runs one of the Morris, Fox & Zhu (1997) start-up cases of share/validation/ (poiseuille,
// couette) the way their tests do, and measures what both tests assert.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "morris_series.h"
#include "validation_run.h"

namespace sph::test {

struct MorrisStartUp {
  double err0225, err045, err1125;  // L2 errors of the start-up profiles at t = 0.0225 .. s
  double steady;                    // L2 error of the fluid (type 1) in memory at t = 1 s
};

// Runs `flow` at N = 20 with `wall` (half or layer) and the case's kernel unless `kernel` names
// another, requires that it reached t = 1 s and wrote its profiles, and lets
// `visit(particles)` look at the final state for the case's own checks.
template <typename Visit>
MorrisStartUp runMorrisStartUp(const std::string& flow, const std::string& wall, Visit&& visit,
                               const std::string& kernel = "") {
  ValidationRun run(flow, "variable N index 20\nvariable wall index " + wall + "\n" +
                              (kernel.empty() ? "" : "variable kernel index " + kernel + "\n"));
  INFO(run.error().value_or(""));
  REQUIRE_FALSE(run.error());
  CHECK(run.system().time == Approx(1.0).epsilon(1e-12));
  const MorrisSeries series(SPH_SOURCE_DIR
                            "/share/reference/morris1997_poiseuille_couette_series.csv");
  MorrisStartUp m{};
  std::tie(m.err0225, m.err045, m.err1125) = startUpErrors(series, flow, run.out());
  CHECK(std::filesystem::exists(run.out() + "/profile_steady.dump"));
  const Particles& P = run.system().particles;
  std::vector<ProfilePoint> fluid;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.type[i] == 1) fluid.push_back({P.x[i].y(), P.v[i].x()});
  }
  REQUIRE(fluid.size() >= 12 * 19);
  m.steady = series.l2Error(flow, MorrisSeries::kSteady, fluid);
  visit(P);
  return m;
}

}  // namespace sph::test
