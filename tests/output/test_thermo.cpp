// Thermo keywords, the one-line header and lines, formats, YAML.
#include <catch2/catch.hpp>
#include <limits>

#include "commands/test_session.h"
#include "core/error.h"
#include "output/thermo.h"
#include "output_fixture.h"

using namespace sph;

namespace {
// Three owned particles and one ghost whose values must never show.
void knownParticles(System& s) {
  test::setBox(s, Vec3(0, 0, 0), Vec3(1, 1, 1));
  test::addParticle(s, {1, 1, Vec3(0.1, 0.1, 0), Vec3(3, 4, 0), Vec3::Zero(), 2.0, 1000, 10});
  test::addParticle(s, {2, 1, Vec3(0.2, 0.1, 0), Vec3(0, 0, 0), Vec3::Zero(), 1.0, 990.5, -20});
  test::addParticle(s, {3, 1, Vec3(0.3, 0.1, 0), Vec3(1, 0, 0), Vec3::Zero(), 0.5, 1012.25, 5});
  s.particles.addGhost(0, Vec3(1, 0, 0));
  s.particles.rho[3] = 5000, s.particles.p[3] = 1e6, s.particles.v[3] = Vec3(100, 0, 0);
  s.step = 7, s.time = 0.5, s.dt = 0.001;
}

RunStats knownStats() {
  RunStats stats;
  stats.cpuSeconds = 2.5, stats.stepsPerSecond = 40, stats.neighborPairs = 12;
  return stats;
}
}  // namespace

TEST_CASE("every thermo keyword has its value over the owned particles", "[output]") {
  System s;
  knownParticles(s);
  const RunStats stats = knownStats();
  const std::vector<std::pair<std::string, double>> table = {
      {"step", 7},
      {"time", 0.5},
      {"dt", 0.001},
      {"atoms", 3},
      {"ke", 25.25},
      {"rhomin", 990.5},
      {"rhomax", 1012.25},
      {"pmin", -20},
      {"pmax", 10},
      {"vmax", 5},
      {"neigh", 12},
      {"cpu", 2.5},
      {"tps", 40},
      // LAMMPS's: 2 KE / ((3 N - 3) k_B) in 3D; pe 0 (no potential); the box's volume
      {"temp", 2 * 25.25 / (6 * 1.380649e-23)},
      {"pe", 0},
      {"etotal", 25.25},
      {"vol", 1},
      // LAMMPS's compute pressure: (Σ m v² + the pair virial)/(3 V)
      {"press", (2 * 25.25 + 3.5) / 3.0},
  };
  s.pairVirial = {7, 3.5};
  REQUIRE(table.size() == thermoKeywordNames().size());
  for (const auto& [name, value] : table) {
    INFO(name);
    CHECK(isThermoKeyword(name));
    const auto v = thermoKeyword(s, stats, name);
    REQUIRE(v);
    CHECK(*v == Approx(value).epsilon(1e-14));
  }
  CHECK_FALSE(thermoKeyword(s, stats, "enthalpy"));
  CHECK_FALSE(isThermoKeyword("enthalpy"));
  // press needs the virial of this step's forces.
  s.pairVirial.step = 6;
  CHECK_THROWS_WITH(thermoKeyword(s, stats, "press"),
                    "the pair forces' virial, which press needs, is computed only at the steps "
                    "whose thermo output asks for press; step 7 has none");
  // compute_modify thermo_temp extra/dof 0: all 3 N degrees of freedom.
  s.thermo.extraDof = 0.0;
  CHECK(*thermoKeyword(s, stats, "temp") == Approx(2 * 25.25 / (9 * 1.380649e-23)));
  // In 2D: 2 N - 2 degrees of freedom, and vol is the area.
  s.thermo.extraDof.reset();
  s.dimension = 2;
  CHECK(*thermoKeyword(s, stats, "temp") == Approx(2 * 25.25 / (4 * 1.380649e-23)));
  test::setBox(s, Vec3(0, 0, -0.5), Vec3(2, 3, 0.5));
  CHECK(*thermoKeyword(s, stats, "vol") == 6.0);
}

TEST_CASE("thermo keywords without particles are 0", "[output]") {
  System s;
  for (const char* name :
       {"atoms", "ke", "rhomin", "rhomax", "pmin", "pmax", "vmax", "temp", "pe", "etotal", "vol"}) {
    INFO(name);
    CHECK(*thermoKeyword(s, RunStats{}, name) == 0.0);
  }
}

TEST_CASE("the default thermo header and line", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  const RunStats stats = knownStats();
  ExpressionHost& host = t.session().expressionHost();
  CHECK(thermoHeader(s, s.thermo, stats, host) ==
        "      step           time             dt      atoms             ke         rhomin      "
        "   rhomax           pmax");
  CHECK(thermoLine(s, s.thermo, stats, host) ==
        "         7            0.5          0.001          3          25.25          990.5     "
        "   1012.25             10");
  CHECK(thermoFooter(s.thermo) == "");
}

TEST_CASE("thermo_modify formats and columns as wide as their names", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  REQUIRE_FALSE(
      t.run("variable h equal 2*3\n"
            "thermo_style custom step ke pmax v_h atoms\n"
            "thermo_modify format int %3d format float %12.6g format pmax %10.3e\n"));
  const RunStats stats = knownStats();
  ExpressionHost& host = t.session().expressionHost();
  CHECK(thermoHeader(s, s.thermo, stats, host) ==
        "step           ke       pmax          v_h atoms");
  CHECK(thermoLine(s, s.thermo, stats, host) == "   7        25.25  1.000e+01            6     3");
  // A column number, a left-aligned format and literal text around the conversion.
  REQUIRE_FALSE(t.run("thermo_modify format none format 1 %-6d format ke ke=%.2f%%\n"));
  CHECK(s.thermo.formatColumn.at("step") == "%-6d");
  CHECK(s.thermo.formatInt.empty());
  CHECK(thermoHeader(s, s.thermo, stats, host) ==
        "step   ke           pmax            v_h      atoms");
  CHECK(thermoLine(s, s.thermo, stats, host) ==
        "7      ke=25.25%             10              6          3");
}

TEST_CASE("thermo_modify norm yes prints the extensive columns per particle", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  REQUIRE_FALSE(
      t.run("compute msum all reduce sum mass\n"
            "compute mmax all reduce max mass\n"
            "variable k equal ke\n"
            "thermo_style custom ke etotal pe c_msum c_mmax v_k rhomax\n"
            "thermo_modify format float %g\n"));
  const RunStats stats = knownStats();
  ExpressionHost& host = t.session().expressionHost();
  const std::string asIs = "25.25  25.25  0    3.5      2 25.25 1012.25";
  CHECK(thermoLine(s, s.thermo, stats, host) == asIs);
  REQUIRE_FALSE(t.run("thermo_modify norm yes\n"));
  // ke, etotal, pe and a sum over 3 particles; a maximum, a variable and rhomax as they are.
  CHECK(thermoLine(s, s.thermo, stats, host) == "8.41667 8.41667  0 1.16667      2 25.25 1012.25");
  REQUIRE_FALSE(t.run("thermo_modify norm no\n"));
  CHECK(thermoLine(s, s.thermo, stats, host) == asIs);
}

TEST_CASE("thermo v_NAME and c_ID columns", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  REQUIRE_FALSE(
      t.run("variable twice equal 2*step\n"
            "compute rmax all reduce max rho\n"
            "thermo_style custom step v_twice c_rmax\n"
            "thermo_modify format float %.6g\n"));
  ExpressionHost& host = t.session().expressionHost();
  CHECK(thermoLine(s, s.thermo, RunStats{}, host) == "         7      14 1012.25");
}

TEST_CASE("thermo columns that cannot be evaluated are RunErrors", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  ExpressionHost& host = t.session().expressionHost();
  REQUIRE_FALSE(t.run("thermo_style custom step v_nope\n"));
  CHECK_THROWS_WITH(thermoLine(s, s.thermo, RunStats{}, host),
                    "thermo: v_nope: undefined variable 'v_nope'");
  REQUIRE_FALSE(t.run("compute rmax all reduce max rho\nthermo_style custom step c_rmax\n"));
  s.computes.clear();  // as if it had gone
  CHECK_THROWS_AS(thermoLine(s, s.thermo, RunStats{}, host), RunError);
  CHECK_THROWS_WITH(thermoLine(s, s.thermo, RunStats{}, host),
                    "thermo: compute 'rmax' (c_rmax) no longer exists");
}

TEST_CASE("thermo_modify line yaml prints LAMMPS-style YAML", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  knownParticles(s);
  REQUIRE_FALSE(
      t.run("variable h equal 2*3\n"
            "compute rmax all reduce max rho\n"
            "thermo_style custom step time dt atoms ke rhomin rhomax pmin pmax vmax "
            "neigh cpu tps v_h c_rmax\n"
            "thermo_modify line yaml\n"));
  const RunStats stats = knownStats();
  ExpressionHost& host = t.session().expressionHost();
  CHECK(thermoHeader(s, s.thermo, stats, host) ==
        "---\n"
        "keywords: ['step', 'time', 'dt', 'atoms', 'ke', 'rhomin', 'rhomax', 'pmin', 'pmax', "
        "'vmax', 'neigh', 'cpu', 'tps', 'v_h', 'c_rmax']\n"
        "data:");
  CHECK(thermoLine(s, s.thermo, stats, host) ==
        "  - [7, 0.5, 0.001, 3, 25.25, 990.5, 1012.25, -20, 10, 5, 12, 2.5, 40, 6, 1012.25]");
  CHECK(thermoFooter(s.thermo) == "...");
  // Full precision unless a format is set; non-finite values as YAML spells them.
  s.time = 1.0 / 3.0;
  s.dt = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_FALSE(t.run("thermo_modify format tps %8.1f\n"));
  const std::string line = thermoLine(s, s.thermo, stats, host);
  CHECK(line.rfind("  - [7, 0.3333333333333333, .nan, 3, ", 0) == 0);
  CHECK(line.find(", 40.0, 6, ") != std::string::npos);
}

TEST_CASE("a new thermo_style resets thermo_modify, keeps thermo N", "[output]") {
  test::TestSession t;
  REQUIRE_FALSE(t.run("thermo 50\nthermo_modify line yaml format float %8.3f lost ignore\n"));
  const ThermoSettings& th = t.session().system().thermo;
  CHECK(th.yaml);
  CHECK(th.formatFloat == "%8.3f");
  CHECK(th.lostIgnore);
  REQUIRE_FALSE(t.run("thermo_style custom step ke\n"));
  CHECK(th.every == 50);
  CHECK(th.columns == std::vector<std::string>{"step", "ke"});
  CHECK_FALSE(th.yaml);
  CHECK(th.formatFloat.empty());
  CHECK_FALSE(th.lostIgnore);
  REQUIRE_FALSE(t.run("thermo_style one\n"));
  CHECK(th.columns == ThermoSettings().columns);
}

TEST_CASE("parseThermoFormat accepts one conversion", "[output]") {
  const std::vector<std::pair<std::string, int>> table = {
      // 0 invalid, 1 integer, 2 real
      {"%8d", 1},   {"%d", 1},     {"%-10i", 1}, {"%12.6g", 2}, {"%e", 2},      {"x=%.3f s", 2},
      {"%%%5d", 1}, {"%g%g", 0},   {"%s", 0},    {"8d", 0},     {"%ld", 0},     {"%", 0},
      {"%5", 0},    {"%1000d", 0}, {"%%", 0},    {"%.3", 0},    {"%+08.3E", 2}, {"% G", 2},
  };
  for (const auto& [format, kind] : table) {
    INFO(format);
    const auto parsed = parseThermoFormat(format);
    CHECK((parsed ? (parsed->kind == ThermoFormat::Kind::Integer ? 1 : 2) : 0) == kind);
  }
  CHECK(parseThermoFormat("%-12.6g")->width == 12);
  CHECK(parseThermoFormat("%-12.6g")->leftAligned);
}
