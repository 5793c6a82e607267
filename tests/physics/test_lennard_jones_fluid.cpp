// The Lennard-Jones fluid of LAMMPS's pair_style sph/lj: Ree's (1980) equation of state, the
// pair formulas against LAMMPS's loop (pair_sph_lj.cpp) written out by hand, the temperature
// e/cv (set ... cv, sph/cv; compute sph/t/atom) and the lattice of units lj.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iterator>

#include "../commands/test_session.h"
#include "sph/equation_of_state.h"

using namespace sph;
using sph::test::TestSession;

TEST_CASE("Ree's Lennard-Jones equation of state: the ideal gas at low density, c^2 = dP/drho",
          "[physics][lammps]") {
  // rho -> 0: P = rho T.
  for (double T : {0.8, 2.0, 10.0}) {
    const double rho = 1e-7;
    CHECK(evaluateLennardJones(rho, T).p == Approx(rho * T).epsilon(1e-5));
  }
  // c^2 is the isothermal derivative of P, checked by central differences over the fluid
  // states of Ree's fit.
  for (double rho : {0.1, 0.5, 0.8, 1.0}) {
    for (double T : {1.5, 2.0, 5.0}) {
      INFO("rho " << rho << " T " << T);
      const double d = 1e-5;
      const double slope =
          (evaluateLennardJones(rho + d, T).p - evaluateLennardJones(rho - d, T).p) / (2 * d);
      REQUIRE(slope > 0.0);
      const double c = evaluateLennardJones(rho, T).soundSpeed;
      CHECK(c * c == Approx(slope).epsilon(1e-8));
    }
  }
  // Attraction: below the ideal gas at moderate density and low temperature, above it where
  // the particles are pressed together.
  CHECK(evaluateLennardJones(0.3, 1.5).p < 0.3 * 1.5);
  CHECK(evaluateLennardJones(1.0, 5.0).p > 1.0 * 5.0);
}

namespace {
constexpr double kSupport = 0.9;  // LAMMPS's h

// Two particles in a 2D box 0.3 apart along (0.8, 0.6), approaching, with LAMMPS's
// per-particle energies and heat capacities (T = E/CV: 2 and 1).
std::string twoParticles(const std::string& pairLines) {
  return "units lj\ndimension 2\n"
         "boundary f f p\n"
         "region box block -2 2 -2 2 -0.5 0.5 units box\n"
         "create_box 1 box\n"
         "create_atoms 1 single 0 0 0 units box\n"
         "create_atoms 1 single 0.24 0.18 0 units box\n"
         "mass 1 0.2\n"
         "set atom 1 sph/rho 0.8 sph/e 0.5 sph/cv 0.25 vx 0.3 vy 0.1\n"
         "set atom 2 sph/rho 0.7 sph/e 0.2 sph/cv 0.2 vx -0.2 vy 0.05\n" +
         pairLines + "thermo 0\nrun 0\n";
}
}  // namespace

TEST_CASE("pair_style sph/lj gives LAMMPS's forces, drho/dt and desph/dt", "[physics][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run(
      twoParticles("pair_style sph/lj\npair_coeff * * 0.75 " + std::to_string(kSupport) + "\n")));
  const Particles& P = t.session().system().particles;
  const size_t a = P.id[0] == 1 ? 0 : 1;
  const double dx = -0.24, dy = -0.18, r = std::sqrt(dx * dx + dy * dy);
  const double m = 0.2, rhoi = 0.8, rhoj = 0.7;
  const double vr = dx * (0.3 + 0.2) + dy * (0.1 - 0.05);
  REQUIRE(vr < 0.0);
  // pair_sph_lj.cpp: LJEOS2 at T = E/CV, P/rho^2 plus the long-range correction (one neighbour
  // each, so LAMMPS adds it once), Monaghan's viscosity on c_i + c_j, Lucy's kernel.
  const PressureState si = evaluateLennardJones(rhoi, 2.0), sj = evaluateLennardJones(rhoj, 1.0);
  const double ih = 1.0 / kSupport, ihcub = ih * ih * ih;
  const double lrc = -11.1701 * (ihcub * ihcub * ihcub - 1.5 * ihcub);
  const double fi = si.p / (rhoi * rhoi) + lrc, fj = sj.p / (rhoj * rhoj) + lrc;
  const double mu = kSupport * vr / (r * r + 0.01 * kSupport * kSupport);
  const double fvisc = -0.75 * (si.soundSpeed + sj.soundSpeed) * mu / (rhoi + rhoj);
  const double d = kSupport - r;
  const double wfd = -19.098593171027440292 * d * d / std::pow(kSupport, 6);
  const double fpair = -m * m * (fi + fj + fvisc) * wfd;
  CHECK(P.f[a][0] == Approx(dx * fpair).epsilon(1e-12));
  CHECK(P.f[a][1] == Approx(dy * fpair).epsilon(1e-12));
  CHECK(P.drho[a] == Approx(m * vr * wfd).epsilon(1e-12));
  CHECK(P.mass[a] * P.de[a] == Approx(-0.5 * fpair * vr).epsilon(1e-12));
  CHECK(P.p[a] == Approx(si.p).epsilon(1e-14));
  CHECK(P.soundSpeed[a] == Approx(si.soundSpeed).epsilon(1e-14));
}

TEST_CASE("set cv and sph/cv, compute sph/t/atom and the Lennard-Jones fluid's temperature",
          "[physics][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\nregion box block 0 3 0 1 -0.5 0.5 units box\ncreate_box 1 box\n"
            "create_atoms 1 single 0.5 0.5 0 units box\ncreate_atoms 1 single 1.5 0.5 0 units box\n"
            "create_atoms 1 single 2.5 0.5 0 units box\nmass 1 0.5\ncompute T all sph/t/atom\n"
            "set atom 1 e 3 cv 1.5\nset atom 2 sph/e 3 sph/cv 1.5\nset atom 3 e 3\n"));
  const System& s = t.session().system();
  const std::vector<double> T = s.findCompute("T")->values(s);
  CHECK(T == std::vector<double>{2.0, 2.0, 3.0});  // cv = 1 unless set
  CHECK(s.particles.cv == std::vector<double>{1.5, 3.0, 1.0});
  CHECK(t.errorOf("set atom 1 cv 0") ==
        "ERROR: set: expected a specific heat capacity in J/(kg K) (> 0) or v_NAME, got '0' "
        "(in.test:1)");
  TestSession u;
  REQUIRE_FALSE(
      u.run("dimension 2\nregion box block 0 3 0 1 -0.5 0.5 units box\ncreate_box 1 box\n"
            "create_atoms 1 single 0.5 0.5 0 units box\n"));
  CHECK(u.errorOf("set atom 1 sph/cv 2") ==
        "ERROR: set: sph/cv is a particle's heat capacity, cv m: particle 1 needs its mass first "
        "(mass or set ... mass) (in.test:1)");
  // The equation of state needs T > 0: the run stops at the first particle without.
  REQUIRE_FALSE(
      u.run("mass 1 1\nset atom 1 density 0.8\npair_style sph/lj\npair_coeff * * 0.1 0.5\nfix 1 "
            "all sph\n"));
  CHECK(u.errorOf("run 1") ==
        "ERROR: step 0: particle 1 has e = 0 and cv = 1: fix pair_style sph/pressure lj "
        "(Ree 1980, T = e/cv) needs a temperature e/cv > 0 (set ... sph/e and sph/cv) "
        "(in.test:1)");
}

TEST_CASE("units lj: lattice takes the reduced density and thermo normalises, as LAMMPS",
          "[scene][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run("units lj\ndimension 2\nlattice hex 0.8\n"));
  // hex: 2 points in a x sqrt(3) a.
  const double a = std::sqrt(2.0 / (0.8 * std::sqrt(3.0)));
  CHECK(t.session().system().lattice->spacing == Approx(a).epsilon(1e-15));
  REQUIRE_FALSE(t.run("units si\nlattice sq 0.8\n"));
  CHECK(t.session().system().lattice->spacing == 0.8);
  REQUIRE_FALSE(t.run("units lj\nthermo_style custom step ke\n"));
  CHECK(t.session().system().thermo.normalize);
  REQUIRE_FALSE(t.run("thermo_modify norm no\nunits si\nthermo_style custom step ke\n"));
  CHECK_FALSE(t.session().system().thermo.normalize);
}

TEST_CASE(
    "sph/lj, sph/t/atom and sph/pressure lj refuse bad words; hybrid/overlay takes one "
    "fluid",
    "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\nregion box block 0 4 0 4 -0.5 0.5 units box\n"
            "create_box 1 box\n"));
  CHECK(t.errorOf("pair_style sph/lj 1") ==
        "ERROR: pair_style sph/lj: expected no arguments (the coefficients go to pair_coeff I J "
        "viscosity h), got 1 argument (unexpected '1') (in.test:1)");
  REQUIRE_FALSE(t.run("pair_style sph/lj\n"));
  CHECK(t.errorOf("pair_coeff * * 1.0") ==
        "ERROR: pair_coeff: expected viscosity h after I J (pair_coeff I J viscosity h), got 1 "
        "argument (in.test:1)");
  CHECK(t.errorOf("pair_coeff * * -1 0.9") ==
        "ERROR: pair_coeff: expected viscosity, LAMMPS's artificial viscosity alpha (>= 0), got "
        "'-1' (in.test:1)");
  REQUIRE_FALSE(t.run("pair_coeff * * 1.0 0.9\n"));
  CHECK(t.errorOf("pair_coeff * * 0.5 0.9") ==
        "ERROR: pair_coeff: sph keeps one artificial viscosity for all pairs of types: an "
        "earlier pair_coeff gave 1, this one 0.5 (in.test:1)");
  CHECK(t.errorOf("compute T all sph/t/atom 1") ==
        "ERROR: compute sph/t/atom: expected no arguments after sph/t/atom, got 1 argument "
        "(unexpected '1') (in.test:1)");
  CHECK(t.errorOf("fix p all sph/pressure lj 1") ==
        "ERROR: fix sph/pressure: expected no arguments after lj, got 1 argument (unexpected "
        "'1') (in.test:1)");
  CHECK(t.errorOf("pair_style hybrid/overlay sph/rhosum 1 sph/idealgas sph/lj") ==
        "ERROR: pair_style hybrid/overlay: sph maps one fluid per pair style: sph/idealgas and "
        "sph/lj each give the pressure (in.test:1)");
}

TEST_CASE("share/examples/lammps/lj_wave.lmp rings and keeps its total energy",
          "[physics][lammps]") {
  std::ifstream in(SPH_SOURCE_DIR "/share/examples/lammps/lj_wave.lmp");
  std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string run = "run                4000";
  REQUIRE(script.find(run) != std::string::npos);
  script.replace(script.find(run), run.size(), "run 500");
  TestSession t;
  REQUIRE_FALSE(t.run(script));
  const Particles& P = t.session().system().particles;
  REQUIRE(P.owned() == 1600);
  double kinetic = 0.0, internal = 0.0, rhoMax = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    kinetic += 0.5 * P.mass[i] * P.v[i].squaredNorm();
    internal += P.mass[i] * P.e[i];
    rhoMax = std::max(rhoMax, P.rho[i]);
  }
  // The wave has moved (at t = 0 all is at rest and rho_max = 0.84) ...
  CHECK(kinetic > 0.5);
  CHECK(rhoMax < 0.835);
  // ... and the energy it took is the internal energy's: 1600 m e = 640 at the start.
  CHECK(kinetic + internal == Approx(640.0).epsilon(1e-7));
}
