// Validation: Sod's shock tube (share/validation/sod/sod.sph) at a small resolution against
// the exact solution, with bounds set from measurements of this code (N = 100 particles per
// unit length: L1(rho) = 0.0098, shock at x = 0.345 against 0.3504; N = 400 gives 0.0070).
#include <catch2/catch.hpp>
#include <filesystem>

#include "../commands/test_session.h"
#include "reference_table.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("Sod shock tube: L1 density error and shock position at N = 100", "[validation]") {
  char pattern[] = "/tmp/sph-sod-XXXXXX";
  const std::string out = mkdtemp(pattern);
  TestSession t;
  t.session().log().setScreen(false);
  const auto error = t.run("variable N index 100\nvariable out index " + out +
                           "\ninclude " SPH_SOURCE_DIR "/share/validation/sod/sod.sph\n");
  INFO(error.value_or(""));
  REQUIRE_FALSE(error);
  CHECK(std::filesystem::exists(out + "/sod.dump"));
  std::filesystem::remove_all(out);

  const test::ReferenceTable exact(SPH_SOURCE_DIR "/share/reference/sod_exact_t0.2.csv");
  const Particles& P = t.session().system().particles;
  double l1 = 0.0, shock = -1.0;
  size_t n = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    const double x = P.x[i].x();
    if (x < -0.5 || x > 0.5) continue;
    l1 += std::abs(P.rho[i] - exact.interpolate("x", "rho", x));
    if (P.rho[i] > 0.2) shock = std::max(shock, x);
    ++n;
  }
  REQUIRE(n > 1000);
  l1 /= static_cast<double>(n);
  INFO("L1(rho) = " << l1 << ", shock at x = " << shock);
  CHECK(t.session().system().time == Approx(0.2).epsilon(1e-12));
  CHECK(l1 < 0.0115);
  CHECK(std::abs(shock - 0.3504) < 0.01);
}
