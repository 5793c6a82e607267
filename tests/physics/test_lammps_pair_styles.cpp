// LAMMPS's SPH pair styles as sph maps them: for two particles, the forces, dρ/dt and de/dt of
// a step-0 force evaluation against LAMMPS's equations (pair_sph_idealgas.cpp,
// pair_sph_taitwater.cpp, pair_sph_rhosum.cpp) written out by hand; the commands' checks.
#include <catch2/catch.hpp>
#include <cmath>

#include "../commands/test_session.h"

using namespace sph;
using sph::test::TestSession;

namespace {
constexpr double kSupport = 0.5;  // LAMMPS's h

// Two particles of types 1 and 2 in a 2D box, 0.3 m apart along (0.8, 0.6), approaching,
// with LAMMPS's per-particle energies E (set sph/e) and densities.
std::string twoParticles(const std::string& pairLines) {
  return "dimension 2\n"
         "boundary f f p\n"
         "region box block -2 2 -2 2 -0.5 0.5 units box\n"
         "create_box 2 box\n"
         "create_atoms 1 single 0 0 0 units box\n"
         "create_atoms 2 single 0.24 0.18 0 units box\n"
         "mass 1 0.2\n"
         "mass 2 0.1\n"
         "set atom 1 sph/rho 1.1 sph/e 0.5 vx 0.3 vy 0.1\n"
         "set atom 2 sph/rho 0.9 sph/e 0.2 vx -0.2 vy 0.05\n" +
         pairLines + "thermo 0\nrun 0\n";
}

// Lucy's kernel of support h as LAMMPS writes its derivative: wfd = dW/dr / r.
double lucyWfd2d(double r) {
  const double d = kSupport - r;
  return -19.098593171027440292 * d * d / std::pow(kSupport, 6);
}

struct Expected {
  double fx, fy, drho, desph;  // on particle 1; desph is LAMMPS's dE/dt
};

// LAMMPS's pair loop for the pair (1, 2) with P/ρ² fi, fj and viscosity term fvisc.
Expected lammpsPair(double fi, double fj, double fvisc, double mi, double mj, double dx, double dy,
                    double vr, double wfd) {
  const double fpair = -mi * mj * (fi + fj + fvisc) * wfd;
  return {dx * fpair, dy * fpair, mj * vr * wfd, -0.5 * fpair * vr};
}

void checkParticleOne(const Particles& P, const Expected& e) {
  const size_t a = P.id[0] == 1 ? 0 : 1;
  CHECK(P.f[a][0] == Approx(e.fx).epsilon(1e-12));
  CHECK(P.f[a][1] == Approx(e.fy).epsilon(1e-12));
  CHECK(P.drho[a] == Approx(e.drho).epsilon(1e-12));
  CHECK(P.mass[a] * P.de[a] == Approx(e.desph).epsilon(1e-12));
}
}  // namespace

TEST_CASE("pair_style sph/idealgas gives LAMMPS's forces, drho/dt and desph/dt",
          "[physics][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run(twoParticles("pair_style sph/idealgas\npair_coeff * * 0.75 " +
                                   std::to_string(kSupport) + "\n")));
  const Particles& P = t.session().system().particles;
  const double dx = -0.24, dy = -0.18, r = std::sqrt(dx * dx + dy * dy);
  const double mi = 0.2, mj = 0.1, rhoi = 1.1, rhoj = 0.9, Ei = 0.5, Ej = 0.2;
  const double vr = dx * (0.3 + 0.2) + dy * (0.1 - 0.05);
  REQUIRE(vr < 0.0);
  // pair_sph_idealgas.cpp
  const double fi = 0.4 * Ei / mi / rhoi, fj = 0.4 * Ej / mj / rhoj;
  const double ci = std::sqrt(0.4 * Ei / mi), cj = std::sqrt(0.4 * Ej / mj);
  const double mu = kSupport * vr / (r * r + 0.01 * kSupport * kSupport);
  const double fvisc = -0.75 * (ci + cj) * mu / (rhoi + rhoj);
  checkParticleOne(P, lammpsPair(fi, fj, fvisc, mi, mj, dx, dy, vr, lucyWfd2d(r)));
  // P = 0.4 rho e, as LAMMPS's P/rho^2 = 0.4 E/(m rho).
  CHECK(P.p[P.id[0] == 1 ? 0 : 1] == Approx(0.4 * rhoi * Ei / mi).epsilon(1e-14));
}

TEST_CASE("pair_style sph/taitwater gives LAMMPS's forces, drho/dt and desph/dt",
          "[physics][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run(twoParticles("pair_style sph/taitwater\npair_coeff * * 1.0 2.0 0.8 " +
                                   std::to_string(kSupport) + "\n")));
  const Particles& P = t.session().system().particles;
  const double dx = -0.24, dy = -0.18, r = std::sqrt(dx * dx + dy * dy);
  const double mi = 0.2, mj = 0.1, rhoi = 1.1, rhoj = 0.9;
  const double vr = dx * (0.3 + 0.2) + dy * (0.1 - 0.05);
  // pair_sph_taitwater.cpp: B = c0^2 rho0 / 7, P/rho^2 = B ((rho/rho0)^7 - 1)/rho^2.
  const double B = 2.0 * 2.0 * 1.0 / 7.0;
  const double fi = B * (std::pow(rhoi, 7) - 1.0) / (rhoi * rhoi);
  const double fj = B * (std::pow(rhoj, 7) - 1.0) / (rhoj * rhoj);
  const double mu = kSupport * vr / (r * r + 0.01 * kSupport * kSupport);
  const double fvisc = -0.8 * (2.0 + 2.0) * mu / (rhoi + rhoj);
  checkParticleOne(P, lammpsPair(fi, fj, fvisc, mi, mj, dx, dy, vr, lucyWfd2d(r)));
}

TEST_CASE("pair_style sph/taitwater/morris gives LAMMPS's forces, drho/dt and desph/dt",
          "[physics][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run(twoParticles("pair_style hybrid sph/taitwater/morris\n"
                         "pair_coeff * * sph/taitwater/morris 1.0 2.0 0.3 " +
                         std::to_string(kSupport) + "\n")));
  const Particles& P = t.session().system().particles;
  const double dx = -0.24, dy = -0.18, r = std::sqrt(dx * dx + dy * dy);
  const double mi = 0.2, mj = 0.1, rhoi = 1.1, rhoj = 0.9;
  const double vx = 0.3 + 0.2, vy = 0.1 - 0.05, vr = dx * vx + dy * vy;
  // pair_sph_taitwater_morris.cpp
  const double B = 2.0 * 2.0 * 1.0 / 7.0, wfd = lucyWfd2d(r);
  const double fi = B * (std::pow(rhoi, 7) - 1.0) / (rhoi * rhoi);
  const double fj = B * (std::pow(rhoj, 7) - 1.0) / (rhoj * rhoj);
  const double fvisc = 2 * 0.3 / (rhoi * rhoj) * mi * mj * wfd;
  const double fpair = -mi * mj * (fi + fj) * wfd;
  const Expected e{dx * fpair + vx * fvisc, dy * fpair + vy * fvisc, mj * vr * wfd,
                   -0.5 * (fpair * vr + fvisc * (vx * vx + vy * vy))};
  checkParticleOne(P, e);
}

TEST_CASE("sph/rhosum in hybrid/overlay sums LAMMPS's quadric kernel before the forces",
          "[physics][lammps]") {
  TestSession t;
  const std::string h = std::to_string(kSupport);
  REQUIRE_FALSE(
      t.run(twoParticles("pair_style hybrid/overlay sph/rhosum 1 sph/idealgas\n"
                         "pair_coeff * * sph/rhosum " +
                         h + "\npair_coeff * * sph/idealgas 0.75 " + h + "\n")));
  const Particles& P = t.session().system().particles;
  const size_t a = P.id[0] == 1 ? 0 : 1;
  // pair_sph_rhosum.cpp, 2D: rho_i = m_i W(0) + m_j W(r), W = 5/(pi h^2) (1 - r^2/h^2)^4.
  const double r2 = 0.24 * 0.24 + 0.18 * 0.18, q = 1.0 - r2 / (kSupport * kSupport);
  const double sigma = 1.5915494309189533576 / (kSupport * kSupport);
  CHECK(P.rho[a] == Approx(0.2 * sigma + 0.1 * sigma * q * q * q * q).epsilon(1e-14));
  // The pressure that the forces saw comes from that density.
  CHECK(P.p[a] == Approx(0.4 * P.rho[a] * 0.5 / 0.2).epsilon(1e-14));
}

TEST_CASE("sph/rhosum sums only over the types its pair_coeff names, as LAMMPS's hybrid/overlay",
          "[physics][lammps]") {
  // Two particles of type 1 and one of type 2 (a wall particle) between them.
  TestSession t;
  const std::string h = std::to_string(kSupport);
  REQUIRE_FALSE(
      t.run("dimension 2\nboundary f f p\nregion box block -2 2 -2 2 -0.5 0.5 units box\n"
            "create_box 2 box\n"
            "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.3 0 0 units box\n"
            "create_atoms 2 single 0.15 0.1 0 units box\n"
            "mass 1 150\nmass 2 100\nset type 1 sph/rho 1000\nset type 2 sph/rho 1234\n"
            "pair_style hybrid/overlay sph/rhosum 1 sph/taitwater\n"
            "pair_coeff * * sph/taitwater 1000 10 1 " +
            h + "\npair_coeff 1 1 sph/rhosum " + h + "\nthermo 0\nrun 0\n"));
  const Particles& P = t.session().system().particles;
  const double sigma = 1.5915494309189533576 / (kSupport * kSupport);
  const double q = 1.0 - 0.09 / (kSupport * kSupport);
  for (size_t i = 0; i < P.owned(); ++i) {
    INFO("particle " << P.id[i]);
    // Type 1 over type 1 only (the wall particle within reach adds nothing); type 2 keeps its
    // own.
    if (P.type[i] == 1) {
      CHECK(P.rho[i] == Approx(150 * sigma * (1.0 + q * q * q * q)).epsilon(1e-14));
    } else {
      CHECK(P.rho[i] == 1234.0);
    }
  }
  t.output();
  REQUIRE_FALSE(t.run("info pairs\n"));
  CHECK(t.output().find("quadric summation density every 1 over types 1") != std::string::npos);
  // The pairs must close over their types: 1 1 and 2 2 without 1 2 is refused at the run.
  TestSession u;
  REQUIRE_FALSE(
      u.run("dimension 2\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 2 box\n"
            "create_atoms 1 single 1 1 0 units box\nmass * 160\nset type 1 sph/rho 1000\n"
            "pair_style hybrid/overlay sph/rhosum 1 sph/taitwater\n"
            "pair_coeff * * sph/taitwater 1000 10 1 0.5\npair_coeff 1 1 sph/rhosum 0.5\n"
            "pair_coeff 2 2 sph/rhosum 0.5\n"));
  CHECK(u.errorOf("run 0") ==
        "ERROR: run: sph sums sph/rhosum's density over every pair within the types its "
        "pair_coeff names (1 2), but none names 1 2: add pair_coeff 1 2 sph/rhosum (in.test:1)");
  REQUIRE_FALSE(u.run("pair_coeff 1 2 sph/rhosum 0.5\nthermo 0\nrun 0\n"));
}

TEST_CASE("LAMMPS's pair styles refuse what sph cannot map, with one ERROR each",
          "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 2 box\n"
            "create_atoms 1 single 1 1 0 units box\nmass * 1\n"));
  CHECK(t.errorOf("pair_style hybrid/overlay sph/rhosum") ==
        "ERROR: pair_style hybrid/overlay: expected N after sph/rhosum, got nothing (in.test:1)");
  CHECK(t.errorOf("pair_style hybrid/overlay sph/idealgas lj/cut 2.5") ==
        "ERROR: pair_style hybrid/overlay: expected one of LAMMPS's SPH pair styles (sph/rhosum, "
        "sph/idealgas, sph/taitwater, sph/taitwater/morris, sph/heatconduction, sph/lj), got "
        "'lj/cut' "
        "(in.test:1)");
  CHECK(t.errorOf("pair_style hybrid sph/rhosum 1 sph/idealgas") ==
        "ERROR: pair_style hybrid: sph maps pair_style hybrid with one style only (each pair of "
        "types would have its own); hybrid/overlay applies several to every pair of types "
        "(in.test:1)");
  REQUIRE_FALSE(
      t.run("pair_style hybrid/overlay sph/rhosum 1 sph/idealgas\n"
            "pair_coeff * * sph/rhosum 0.5\n"));
  CHECK(t.errorOf("pair_coeff * * sph/idealgas 0.75 0.6") ==
        "ERROR: pair_coeff: sph keeps one kernel support h for all pairs of types: an earlier "
        "pair_coeff gave 0.5, this one 0.6 (in.test:1)");
  CHECK(t.errorOf("pair_coeff * * sph/taitwater 1 1 1 0.5") ==
        "ERROR: pair_coeff: expected a style of the pair style (sph/rhosum, sph/idealgas) or "
        "none, got 'sph/taitwater' (in.test:1)");
  CHECK(t.errorOf("pair_coeff * * sph/idealgas 0.75") ==
        "ERROR: pair_coeff: expected viscosity h after I J sph/idealgas (pair_coeff I J "
        "sph/idealgas viscosity h), got 1 argument (in.test:1)");
  // A style without its pair_coeff stops the run before it starts.
  CHECK(t.errorOf("run 0") ==
        "ERROR: run: pair_style hybrid/overlay has no pair_coeff for sph/idealgas yet (help "
        "pair_style sph/idealgas) (in.test:1)");
  // Each style alone: its pair_style words and its pair_coeff words.
  TestSession u;
  REQUIRE_FALSE(
      u.run("dimension 2\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 1 box\n"));
  CHECK(u.errorOf("pair_style sph/rhosum") ==
        "ERROR: pair_style sph/rhosum: expected N (then pair_coeff I J h), got 0 arguments "
        "(in.test:1)");
  CHECK(u.errorOf("pair_style sph/rhosum -1") ==
        "ERROR: pair_style sph/rhosum: expected N, the steps between density summations (0: "
        "never, as LAMMPS), got '-1' (in.test:1)");
  CHECK(u.errorOf("pair_style sph/taitwater 1") ==
        "ERROR: pair_style sph/taitwater: expected no arguments (the coefficients go to "
        "pair_coeff I J rho0 c0 alpha h), got 1 argument (unexpected '1') (in.test:1)");
  REQUIRE_FALSE(u.run("pair_style sph/taitwater\n"));
  CHECK(u.errorOf("pair_coeff * * 1000 10 1") ==
        "ERROR: pair_coeff: expected rho0 c0 alpha h after I J (pair_coeff I J rho0 c0 alpha h), "
        "got 3 arguments (in.test:1)");
  CHECK(u.errorOf("pair_coeff * * 0 10 1 0.03") ==
        "ERROR: pair_coeff: expected rho0, the reference density in kg/m^3 (> 0), got '0' "
        "(in.test:1)");
  REQUIRE_FALSE(u.run("pair_style sph/taitwater/morris\n"));
  CHECK(u.errorOf("pair_coeff * * 1000 10 -1 0.03") ==
        "ERROR: pair_coeff: expected viscosity, the dynamic viscosity in Pa s (> 0), got '-1' "
        "(in.test:1)");
  REQUIRE_FALSE(u.run("pair_style sph/idealgas\npair_coeff * * 0.5 0.03\n"));
  CHECK(u.errorOf("pair_coeff * * 0.6 0.03") ==
        "ERROR: pair_coeff: sph keeps one artificial viscosity for all pairs of types: an "
        "earlier pair_coeff gave 0.5, this one 0.6 (in.test:1)");
  REQUIRE_FALSE(u.run("pair_style sph/taitwater\npair_coeff * * 1000 10 1 0.03\n"));
  CHECK(u.errorOf("pair_coeff * * 1000 12 1 0.03") ==
        "ERROR: pair_coeff: sph keeps one sound speed c0 for all pairs of types: an earlier "
        "pair_coeff gave 10, this one 12 (in.test:1)");
  CHECK(u.errorOf("pair_coeff * * 1000 10 0.5 0.03") ==
        "ERROR: pair_coeff: sph keeps one artificial viscosity for all pairs of types: an "
        "earlier pair_coeff gave 1, this one 0.5 (in.test:1)");

  REQUIRE_FALSE(t.run("pair_coeff * * sph/idealgas 0.75 0.5\n"));
  CHECK(t.session().system().pair->describe() ==
        "lucy 0.25 artVisc 1.267731382092775 0 (c_a + c_b)/2 0.0025 lammps pressure idealgas "
        "gamma 1.4 continuity averaged energy quadric summation density every 1");
}
