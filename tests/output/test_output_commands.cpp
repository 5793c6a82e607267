// The output commands in a session: what they set up, write and remove.
#include <catch2/catch.hpp>

#include "commands/test_session.h"
#include "output/compute_reduce.h"
#include "output/dump_custom.h"
#include "output/dump_vtu.h"
#include "output_fixture.h"

using namespace sph;
using sph::test::TempDir;
using sph::test::TestSession;

namespace {
void twoParticles(System& s) {
  test::setBox(s, Vec3(0, 0, 0), Vec3(1, 1, 1));
  test::addParticle(s, {1, 1, Vec3(0.25, 0.5, 0), Vec3(1, 0, 0), Vec3::Zero(), 0.5, 1000, 2});
  test::addParticle(s, {2, 2, Vec3(0.75, 0.5, 0), Vec3(0, 1, 0), Vec3::Zero(), 0.5, 1001, 3});
}
}  // namespace

TEST_CASE("dump vtu, dump_modify and undump", "[output]") {
  TempDir dir;
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  REQUIRE_FALSE(
      t.run("compute integ all sph/integrity/atom\n"
            "dump movie all vtu 100 " +
            dir / "out/f_*.vtu" + " force c_integ rho\n"));
  REQUIRE(s.dumps.size() == 1);
  const auto* vtu = dynamic_cast<const DumpVtu*>(s.findDump("movie"));
  REQUIRE(vtu);
  CHECK(vtu->every() == 100);
  CHECK(vtu->group() == "all");
  CHECK(vtu->params().file == dir / "out/f_*.vtu");
  std::vector<std::string> names;
  for (const auto& f : vtu->fields()) names.push_back(f.name);
  CHECK(names ==
        std::vector<std::string>{"id", "type", "mass", "velocity", "rho", "p", "force", "c_integ"});
  REQUIRE(vtu->collection());
  CHECK(vtu->collection()->pvdPath() == dir / "out/f.pvd");
  REQUIRE_FALSE(t.run("dump_modify movie every 250\n"));
  CHECK(vtu->every() == 250);
  REQUIRE_FALSE(t.run("undump movie\n"));
  CHECK(s.dumps.empty());
}

TEST_CASE("dump custom keeps its columns and group", "[output]") {
  TempDir dir;
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  s.particles.groupMask[1] |= 2u;
  REQUIRE(s.groups.define("upper") == 2u);
  REQUIRE_FALSE(
      t.run("compute prho all sph/rho/atom\n"
            "dump text upper custom 10 " +
            dir / "d.txt" + " id x c_prho c\n"));
  const auto* custom = dynamic_cast<DumpCustom*>(s.findDump("text"));
  REQUIRE(custom);
  CHECK(custom->groupBit() == 2u);
  REQUIRE(custom->params().fields.size() == 4);
  CHECK(custom->params().fields[2].computeId == "prho");
  CHECK(custom->params().fields[3].field->name == "c");
  s.findDump("text")->write(s);
  const std::string text = test::readText(dir / "d.txt");
  CHECK(text.substr(text.find("ITEM: ATOMS")) == "ITEM: ATOMS id x c_prho c\n2 0.75 1001 0\n");
}

TEST_CASE("write_dump writes one snapshot now, without a collection", "[output]") {
  TempDir dir;
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  s.step = 42;
  REQUIRE_FALSE(t.run("write_dump all vtu " + dir / "snap_*.vtu" +
                      " force\n"
                      "write_dump all vtu " +
                      dir / "fixed.vtu" +
                      "\n"
                      "write_dump all custom " +
                      dir / "one.txt" + " id type\n"));
  CHECK(std::filesystem::exists(dir / "snap_42.vtu"));
  CHECK(std::filesystem::exists(dir / "fixed.vtu"));
  CHECK_FALSE(std::filesystem::exists(dir / "snap.pvd"));
  CHECK_FALSE(std::filesystem::exists(dir / "snap.vtu.series"));
  CHECK(
      test::readText(dir / "one.txt").rfind("ITEM: TIMESTEP\n42\nITEM: NUMBER OF ATOMS\n2\n", 0) ==
      0);
  CHECK(s.dumps.empty());
}

TEST_CASE("write_dump that cannot write is an error naming the file", "[output]") {
  TempDir dir;
  TestSession t;
  twoParticles(t.session().system());
  { std::ofstream blocker(dir / "blocker"); }
  const std::string error = t.errorOf("write_dump all vtu " + dir / "blocker/x.vtu");
  CHECK(error.rfind("ERROR: write_dump: cannot write '" + dir / "blocker/x.vtu" + "'", 0) == 0);
}

TEST_CASE("compute and uncompute", "[output]") {
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  REQUIRE_FALSE(t.run("compute rmax all reduce max rho\ncompute pp all sph/p/atom\n"));
  REQUIRE(s.computes.size() == 2);
  const auto* reduce = dynamic_cast<const ComputeReduce*>(s.findCompute("rmax"));
  REQUIRE(reduce);
  CHECK(reduce->params().mode == ReduceMode::Max);
  CHECK(reduce->scalar(s) == 1001);
  CHECK(s.findCompute("pp")->style() == "sph/p/atom");
  REQUIRE_FALSE(t.run("uncompute rmax\n"));
  CHECK(s.findCompute("rmax") == nullptr);
  CHECK(s.computes.size() == 1);
}

TEST_CASE("a compute in use cannot be removed", "[output]") {
  TempDir dir;
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  REQUIRE_FALSE(
      t.run("compute pp all sph/p/atom\ncompute pmax all reduce max c_pp\n"
            "thermo_style custom step c_pmax\n"
            "dump d all custom 1 " +
            dir / "d.txt" + " id c_pp\n"));
  CHECK(t.errorOf("uncompute pmax") ==
        "ERROR: uncompute: compute 'pmax' is used by thermo_style (c_pmax); change thermo_style "
        "first (in.test:1)");
  CHECK(t.errorOf("uncompute pp") ==
        "ERROR: uncompute: compute 'pp' is used by dump 'd'; undump it first (in.test:1)");
  REQUIRE_FALSE(t.run("undump d\n"));
  CHECK(t.errorOf("uncompute pp") ==
        "ERROR: uncompute: compute 'pp' is used by compute 'pmax'; uncompute it first (in.test:1)");
  CHECK(s.computes.size() == 2);
  REQUIRE_FALSE(t.run("thermo_style one\nuncompute pmax\nuncompute pp\n"));
  CHECK(s.computes.empty());
}

TEST_CASE("thermo, thermo_style and thermo_modify set the thermo settings", "[output]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable later equal 1\n"
            "compute rmax all reduce max rho\n"
            "thermo 100\n"
            "thermo_style custom step time v_later v_notyet c_rmax\n"
            "thermo_modify format int %6d format float %.4e format c_rmax %9.2f "
            "line yaml lost ignore\n"));
  const ThermoSettings& th = t.session().system().thermo;
  CHECK(th.every == 100);
  CHECK(th.columns == std::vector<std::string>{"step", "time", "v_later", "v_notyet", "c_rmax"});
  CHECK(th.formatInt == "%6d");
  CHECK(th.formatFloat == "%.4e");
  CHECK(th.formatColumn == std::map<std::string, std::string>{{"c_rmax", "%9.2f"}});
  CHECK(th.yaml);
  CHECK(th.lostIgnore);
  REQUIRE_FALSE(t.run("thermo_modify line one lost error\nthermo 0\n"));
  CHECK_FALSE(th.yaml);
  CHECK_FALSE(th.lostIgnore);
  CHECK(th.every == 0);
}

TEST_CASE("a failed output command changes nothing", "[output]") {
  TempDir dir;
  TestSession t;
  System& s = t.session().system();
  twoParticles(s);
  REQUIRE(t.run("dump d all vtu 10 " + dir / "x_*.vtu" + " force nosuchfield\n"));
  CHECK(s.dumps.empty());
  REQUIRE(t.run("compute r all reduce max rho p\n"));
  CHECK(s.computes.empty());
  REQUIRE_FALSE(t.run("thermo_style custom step ke\nthermo_modify format float %8.3f\n"));
  REQUIRE(t.run("thermo_modify line yaml format int %8.3f\n"));
  CHECK_FALSE(s.thermo.yaml);
  CHECK(s.thermo.formatInt.empty());
  REQUIRE(t.run("thermo_style custom step c_none\n"));
  CHECK(s.thermo.columns == std::vector<std::string>{"step", "ke"});
  CHECK(s.thermo.formatFloat == "%8.3f");
  REQUIRE_FALSE(t.run("dump d all vtu 10 " + dir / "x_*.vtu" + "\n"));
  REQUIRE(t.run("dump_modify d every 5 every 0\n"));
  CHECK(s.findDump("d")->every() == 10);
  CHECK_FALSE(std::filesystem::exists(dir / "x_0.vtu"));  // nothing written before a run
}
