// fix wall/sph: the Monaghan-type repulsion, and which way each plane pushes (LIGGGHTS's
// semantics: the nearer plane, away from it on the particle's own side).
#include <catch2/catch.hpp>
#include <cmath>

#include "../commands/test_session.h"

using namespace sph;
using sph::test::TestSession;

namespace {
constexpr double kR0 = 0.002, kD = 5.0, kMass = 1e-3;

// a = D ((r0/r)^4 - (r0/r)^2)/r for r < r0.
double repulsion(double r) {
  const double s2 = (kR0 / r) * (kR0 / r);
  return kD * (s2 * s2 - s2) / r;
}

// fx of particles at these x after `run 0` with `wall` (no pair forces reach: 1 m apart).
std::vector<double> forcesAt(const std::vector<double>& xs, const std::string& wall) {
  TestSession t;
  std::string script =
      "dimension 2\nboundary f f p\nregion box block -10 10 -10 10 -0.5 0.5 units box\n"
      "create_box 1 box\nmass 1 " +
      std::to_string(kMass) + "\n";
  for (size_t k = 0; k < xs.size(); ++k) {
    script += fmt::format("create_atoms 1 single {} {} 0 units box\n", xs[k], 1.0 * k);
  }
  script += "set type 1 density 1000\npair_style sph wendland 0.01\npair_coeff * *\n" + wall +
            "\nthermo 0\nrun 0\n";
  REQUIRE_FALSE(t.run(script));
  const Particles& P = t.session().system().particles;
  std::vector<double> f(xs.size());
  for (size_t i = 0; i < P.owned(); ++i) f[static_cast<size_t>(P.id[i] - 1)] = P.f[i][0];
  return f;
}
}  // namespace

TEST_CASE("a wall/sph plane pushes each particle within r0 away on its own side",
          "[physics][walls]") {
  // One plane at x = 0: the particles at +0.5 r0 and -0.5 r0 are pushed apart, those beyond
  // r0 on either side feel nothing (a plane inside the fluid is a dam, as LIGGGHTS's SPH
  // tutorial has it).
  const std::vector<double> f =
      forcesAt({0.5 * kR0, -0.5 * kR0, 1.5 * kR0, -1.5 * kR0, 0.0},
               fmt::format("fix dam all wall/sph xplane 0 NULL {} {}", kR0, kD));
  CHECK(f[0] == Approx(kMass * repulsion(0.5 * kR0)).epsilon(1e-12));
  CHECK(f[1] == Approx(-kMass * repulsion(0.5 * kR0)).epsilon(1e-12));
  CHECK(f[2] == 0.0);
  CHECK(f[3] == 0.0);
  CHECK(f[4] == 0.0);  // on the plane: no side
  // Two planes: the nearer one acts, each towards the inside between them and away from it
  // outside; very close, r is taken as 0.05 r0.
  const std::vector<double> g =
      forcesAt({0.3 * kR0, 1.0 - 0.3 * kR0, 1.0 + 0.3 * kR0, -0.01 * kR0},
               fmt::format("fix box all wall/sph xplane 0 1 {} {}", kR0, kD));
  CHECK(g[0] == Approx(kMass * repulsion(0.3 * kR0)).epsilon(1e-12));
  CHECK(g[1] == Approx(-kMass * repulsion(0.3 * kR0)).epsilon(1e-9));
  CHECK(g[2] == Approx(kMass * repulsion(0.3 * kR0)).epsilon(1e-9));
  CHECK(g[3] == Approx(-kMass * repulsion(0.05 * kR0)).epsilon(1e-12));
}

TEST_CASE("wall/reflect mirrors a particle that crossed a wall, and only that one",
          "[physics][walls]") {
  // Three particles far apart (no pair forces), moving 1 m/s; in one step of 2 ms the first
  // crosses xlo = 0 by 1 mm and the second xhi = EDGE (10 m) by 1 mm; the third crosses nothing.
  TestSession t;
  REQUIRE_FALSE(t.run(
      "dimension 2\nboundary f f p\nregion box block -10 10 -10 10 -0.5 0.5 units box\n"
      "create_box 1 box\nmass 1 0.001\n"
      "create_atoms 1 single 0.001 0 0 units box\ncreate_atoms 1 single 9.999 1 0 units box\n"
      "create_atoms 1 single 5 2 0 units box\nset type 1 density 1000\n"
      "pair_style sph wendland 0.01\npair_coeff * *\nfix move all nve/sph\n"
      "fix keep all wall/reflect xlo 0 xhi EDGE units box\n"
      "set atom 1 vx -1\nset atom 2 vx 1\nset atom 3 vx -1\ntimestep 0.002\nthermo 0\nrun 1\n"));
  const Particles& P = t.session().system().particles;
  std::vector<Vec3> x(3), v(3);
  for (size_t i = 0; i < P.owned(); ++i) {
    x[static_cast<size_t>(P.id[i] - 1)] = P.x[i];
    v[static_cast<size_t>(P.id[i] - 1)] = P.v[i];
  }
  CHECK(x[0][0] == Approx(0.001).epsilon(1e-12));
  CHECK(v[0][0] == 1.0);
  CHECK(x[1][0] == Approx(9.999).epsilon(1e-12));
  CHECK(v[1][0] == -1.0);
  CHECK(x[2][0] == Approx(4.998).epsilon(1e-12));
  CHECK(v[2][0] == -1.0);
  CHECK(x[1][1] == 1.0);  // along the wall nothing changes
  CHECK(t.session().system().fixes.back()->describe() == "wall/reflect xlo 0 m xhi 10 m");
}
