// LAMMPS's and LIGGGHTS's forms that scripts already hold: the settings that mean nothing in
// sph (each one NOTE, nothing changed), EDGE in regions, a 2D box from z = 0, universe and
// uloop variables, and the density field.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/state_description.h"
#include "domain/region_block.h"
#include "test_session.h"

using namespace sph;
using sph::test::TestSession;

namespace {
// A 2D scene of 4 x 2 particles in a box of 4 x 2 lattice cells.
const char* kScene =
    "dimension 2\n"
    "lattice sq 0.001\n"
    "region box block 0 4 0 2 -0.5 0.5\n"
    "create_box 1 box\n"
    "create_atoms 1 box\n"
    "mass 1 1e-3\n";
}  // namespace

TEST_CASE("LAMMPS's settings without meaning here print one NOTE and change nothing",
          "[commands][lammps]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"newton on",
       "NOTE: newton: sph decides Newton's third law itself (its pair loop computes a pair once "
       "within a chunk of columns and from both sides across chunks); nothing changed"},
      {"newton off off", ""},
      {"atom_modify map array sort 0 0",
       "NOTE: atom_modify: sph keeps its own map from IDs to particles and sorts the particles "
       "by cell at every neighbour rebuild; nothing changed"},
      {"atom_modify id yes first all", ""},
      {"communicate single vel yes",
       "NOTE: communicate: sph's ghost particles always carry positions, velocities, densities "
       "and pressures out to the neighbour cutoff; nothing changed"},
      {"comm_modify mode single cutoff 0.01 vel yes",
       "NOTE: comm_modify: sph's ghost particles always carry positions, velocities, densities "
       "and pressures out to the neighbour cutoff; nothing changed"},
  };
  for (const auto& [line, note] : cases) {
    INFO(line);
    TestSession t;
    REQUIRE_FALSE(t.run(kScene));
    const std::string before = describeState(t.session().system(), t.session().variables());
    t.output();
    REQUIRE_FALSE(t.run(line + "\n"));
    const std::string printed = t.output();
    // Exactly one NOTE line; the line's first word names the command.
    CHECK(std::count(printed.begin(), printed.end(), '\n') == 1);
    CHECK(printed.rfind("NOTE: " + line.substr(0, line.find(' ')) + ": ", 0) == 0);
    if (!note.empty()) CHECK(printed == note + "\n");
    CHECK(t.errors().empty());
    CHECK(describeState(t.session().system(), t.session().variables()) == before);
  }
}

TEST_CASE(
    "compute_modify thermo_temp extra/dof sets temp's degrees of freedom; thermo_style "
    "resets it",
    "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run(kScene));
  t.output();
  REQUIRE_FALSE(t.run("compute_modify thermo_temp dynamic yes\n"));
  CHECK(t.output() ==
        "NOTE: compute_modify: sph's temperature counts the particles of every step, as with "
        "dynamic yes; dynamic changed nothing\n");
  CHECK_FALSE(t.session().system().thermo.extraDof.has_value());
  REQUIRE_FALSE(t.run("compute_modify thermo_temp extra/dof 0 dynamic no\n"));
  CHECK(t.session().system().thermo.extraDof == 0.0);
  REQUIRE_FALSE(t.run("compute_modify thermo_temp extra 1.5\n"));
  CHECK(t.session().system().thermo.extraDof == 1.5);
  REQUIRE_FALSE(t.run("thermo_style custom step temp\n"));
  CHECK_FALSE(t.session().system().thermo.extraDof.has_value());
}

TEST_CASE("EDGE in a region bound is the box's face, in metres whatever the units",
          "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run(kScene));
  // Lattice units (0.001 m): 2 -> 0.002 m; EDGE -> the box face (0 .. 0.004 m in x).
  REQUIRE_FALSE(
      t.run("region right block 2 EDGE EDGE EDGE EDGE EDGE\n"
            "region low block EDGE EDGE -INF 0.0005 EDGE EDGE units box\n"
            "group right region right\n"
            "group low region low\n"));
  const auto& regions = t.session().system().regions;
  Vec3 lo, hi;
  regions.at("right")->bounds(lo, hi);
  CHECK(lo.x() == 0.002);
  CHECK(hi.x() == 0.004);
  CHECK(lo.y() == 0.0);
  CHECK(hi.y() == 0.002);
  CHECK(lo.z() == -0.0005);
  CHECK(hi.z() == 0.0005);
  regions.at("low")->bounds(lo, hi);
  CHECK(lo.y() == -std::numeric_limits<double>::infinity());
  CHECK(hi.y() == 0.0005);
  // The particles sit at cell corners: x = 0, 1, 2, 3 mm and y = 0, 1 mm.
  REQUIRE_FALSE(t.run("print \"$(count(right)) $(count(low))\"\n"));
  CHECK(t.output().find("4 4\n") != std::string::npos);
  // A lower bound above the upper one, once EDGE is resolved.
  CHECK(t.errorOf("region bad block 5 EDGE EDGE EDGE EDGE EDGE") ==
        "ERROR: region block: expected XHI >= XLO, got 'EDGE' (in.test:1)");
}

TEST_CASE("a 2D box may start at z = 0, as in LAMMPS", "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\n"
            "lattice sq 0.01\n"
            "region box block 0 10 0 4 0 0.1\n"
            "create_box 1 box\n"
            "create_atoms 1 box\n"));
  const System& s = t.session().system();
  CHECK(s.box.lo.z() == 0.0);
  CHECK(s.particles.owned() == 40);
  for (size_t i = 0; i < s.particles.owned(); ++i) CHECK(s.particles.x[i].z() == 0.0);
}

TEST_CASE("universe and uloop variables are index and loop on one partition",
          "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable a universe x y\n"
            "variable n uloop 10 pad\n"
            "print \"${a} ${n}\"\n"
            "next a n\n"
            "print \"${a} ${n}\"\n"
            "variable a universe z\n"  // exists already: unchanged, as index
            "print \"${a}\"\n"));
  CHECK(t.output() == "x 01\ny 02\ny\n");
}

TEST_CASE("set sph/e is LAMMPS's energy of the particle: e = E / m", "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\n"
            "lattice sq 1.0\n"
            "region box block 0 4 0 1 -0.5 0.5 units box\n"
            "create_box 2 box\n"
            "create_atoms 1 box\n"
            "region right block 2 EDGE EDGE EDGE EDGE EDGE units box\n"
            "set region right type 2\n"
            "mass 1 1\n"
            "mass 2 0.25\n"
            // LAMMPS's shock2d: p = 0.4 rho e / m gives 1 and 0.25
            "set type 1 sph/e 2.5\n"
            "set type 2 sph/e 0.625 sph/rho 0.25\n"
            "set type 1 meso_e 5 e 3\n"));
  const Particles& P = t.session().system().particles;
  REQUIRE(P.owned() == 4);
  for (size_t i = 0; i < P.owned(); ++i) {
    INFO(i);
    CHECK(P.e[i] == (P.type[i] == 1 ? 3.0 : 2.5));
  }
  // The mass a keyword before it in the same command sets.
  REQUIRE_FALSE(t.run("set type 1 mass 4 sph/e 2\n"));
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.type[i] == 1) CHECK(P.e[i] == 0.5);
  }
  // The energy per particle needs the mass.
  TestSession u;
  REQUIRE_FALSE(
      u.run("dimension 2\nlattice sq 1.0\nregion box block 0 2 0 1 -0.5 0.5 units box\n"
            "create_box 1 box\ncreate_atoms 1 box\n"));
  CHECK(u.errorOf("set group all sph/e 1") ==
        "ERROR: set: sph/e is a particle's energy, e m: particle 1 needs its mass first (mass or "
        "set ... mass) (in.test:1)");
}

TEST_CASE("dump_modify first yes writes at the start of the next run whatever its step",
          "[commands][lammps]") {
  const std::string dir = (std::filesystem::temp_directory_path() / "sph_dump_first").string();
  std::filesystem::remove_all(dir);
  TestSession t;
  REQUIRE_FALSE(t.run("boundary f f p\n" + std::string(kScene) +
                      "pair_style sph wendland 0.0013\npair_coeff * *\nset group all density "
                      "1000\nfix eos all sph/pressure Tait 1e4 1000 7\nfix i all nve/sph\n"
                      "timestep 1e-5\nrun 3\n"
                      "dump d all custom 10 " +
                      dir +
                      "/a.txt id x\n"
                      "dump e all custom 10 " +
                      dir +
                      "/b.txt id x\n"
                      "dump_modify d first yes\n"
                      "run 12\nrun 5\n"));
  const auto steps = [&](const std::string& file) {
    std::ifstream in(dir + "/" + file);
    std::string line, out;
    while (std::getline(in, line)) {
      if (line == "ITEM: TIMESTEP") std::getline(in, line), out += line + " ";
    }
    return out;
  };
  // Steps 3 .. 15, then 15 .. 20. d: step 3 (the start of the run after dump_modify, once: not
  // step 15), then the multiples of 10; e: the multiples only.
  CHECK(steps("a.txt") == "3 10 20 ");
  CHECK(steps("b.txt") == "10 20 ");
  std::filesystem::remove_all(dir);
}

TEST_CASE("units lj takes the numbers as they are, with LAMMPS's lj defaults",
          "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(t.run("units lj\n"));
  CHECK(t.output().rfind("NOTE: units lj: sph computes with the script's numbers as they are", 0) ==
        0);
  const System& s = t.session().system();
  CHECK(s.units == "lj");
  CHECK(s.dt == 0.005);
  CHECK(s.thermo.normalize);
  // Repeating it changes nothing; a timestep after it stays.
  REQUIRE_FALSE(t.run("timestep 0.001\nthermo_modify norm no\nunits lj\n"));
  CHECK(s.dt == 0.001);
  CHECK_FALSE(s.thermo.normalize);
  // temp with k_B = 1: 2 KE / (dof k_B) for two particles of mass 2 at speed 1 in 2D.
  REQUIRE_FALSE(
      t.run("dimension 2\nregion box block 0 4 0 4 -0.5 0.5 units box\ncreate_box 1 box\n"
            "create_atoms 1 single 1 1 0 units box\ncreate_atoms 1 single 3 3 0 units box\n"
            "mass 1 2\nvelocity all set 1 0 0\n"
            "variable T equal temp\nprint \"T = ${T}\"\n"));
  // dof = 2 N - 2 = 2, KE = 2: T = 2.
  CHECK(t.output().find("T = 2\n") != std::string::npos);
  // Back to si: LAMMPS's si defaults again.
  REQUIRE_FALSE(t.run("units si\n"));
  CHECK(s.dt == 1e-8);
}

TEST_CASE("f_ID gives fix gravity's potential energy and fix dt/reset's last change",
          "[commands][lammps]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\nboundary f f p\nregion box block 0 4 0 4 -0.5 0.5 units box\n"
            "create_box 1 box\n"
            "create_atoms 1 single 1 1 0 units box\ncreate_atoms 1 single 3 2 0 units box\n"
            "mass 1 2\nset group all density 1000\n"
            "pair_style sph wendland 0.1\npair_coeff * *\n"
            "fix g all gravity -9.81 vector 0 1 0\n"
            "variable pe equal f_g\nprint \"pe = ${pe}\"\n"));
  // -sum m g.x = 2 * 9.81 * (1 + 2)
  CHECK(t.output().find("pe = 58.86\n") != std::string::npos);
  // dt/reset: from rest under gravity alone, XMAX = |a| dt^2/2 gives dt = sqrt(2 XMAX/g).
  REQUIRE_FALSE(
      t.run("fix nve all nve/sph\nfix dt all dt/reset 1 NULL 1 0.001 units box\n"
            "timestep 1e-5\nthermo_style custom step dt f_dt f_g\nthermo 1\nrun 1\n"));
  const System& s = t.session().system();
  // Step 0 set it from the forces at rest; step 1 from the speed they gave (smaller).
  const double atRest = std::sqrt(2.0 * 0.001 / 9.81);
  CHECK(s.dt < atRest);
  const double v = 9.81 * atRest, a = 9.81;
  double expected = std::min(0.001 / v, atRest);
  const double moved = expected * v + 0.5 * a * expected * expected;
  if (moved > 0.001) expected *= 0.001 / moved;
  CHECK(s.dt == Approx(expected).epsilon(1e-12));
  CHECK(t.output().find("       1 ") != std::string::npos);
  // f_ID of a fix without a number, and XMAX in lattice units without a lattice.
  CHECK(t.errorOf("thermo_style custom step f_nve") ==
        "ERROR: thermo_style: fix 'nve' (f_nve, nve/sph) gives no number for f_ID (in.test:1)");
  CHECK(t.errorOf("fix d2 all dt/reset 1 NULL NULL 0.5") ==
        "ERROR: fix dt/reset: XMAX is in lattice units (the default) but there is no lattice; "
        "give units box or define a lattice (in.test:1)");
  CHECK(t.errorOf("fix d2 all dt/reset 1 0.1 0.01 0.5 units box") ==
        "ERROR: fix dt/reset: TMAX is below TMIN (in.test:1)");
}

TEST_CASE("plain fix nve is nve/sph, with a NOTE, to the bit", "[commands][lammps]") {
  const std::string scene =
      "dimension 2\nlattice sq 0.001\nregion box block 0 6 0 6 -0.5 0.5\ncreate_box 1 box\n"
      "create_atoms 1 box\nmass 1 1e-3\nset group all density 1000\nvelocity all set 0.1 0 0\n"
      "set atom 7 vx 0.3\n"
      "pair_style sph wendland 0.0013 artVisc 0.1 0 10 1.69e-8\npair_coeff * *\n"
      "fix rho all sph/density/continuity\nfix eos all sph/pressure Tait 1.4e4 1000 7 0\n"
      "timestep 1e-5\nthermo 0\n";
  TestSession plain, native;
  REQUIRE_FALSE(plain.run(scene + "fix i all nve\n"));
  CHECK(plain.output().find("NOTE: fix nve: sph's particles are SPH particles, so this is fix "
                            "nve/sph") != std::string::npos);
  REQUIRE_FALSE(native.run(scene + "fix i all nve/sph\n"));
  REQUIRE_FALSE(plain.run("run 20\n"));
  REQUIRE_FALSE(native.run("run 20\n"));
  const Particles &a = plain.session().system().particles, &b = native.session().system().particles;
  REQUIRE(a.owned() == b.owned());
  bool same = true;
  for (size_t i = 0; i < a.owned(); ++i) {
    same = same && a.x[i] == b.x[i] && a.v[i] == b.v[i] && a.rho[i] == b.rho[i];
  }
  CHECK(same);
  // The flow moved the particles and their densities.
  CHECK(a.rho[0] != 1000.0);
  CHECK(plain.errorOf("fix j all nve 1") ==
        "ERROR: fix nve: expected no arguments after nve, got 1 argument (unexpected '1') "
        "(in.test:1)");
}
