// TAB completion candidates, without readline: what the shell offers in each position.
#include <catch2/catch.hpp>
#include <sstream>

#include "app/registry.h"
#include "app/session.h"
#include "shell/completion.h"
#include "shell/interpreter.h"

using namespace sph;

TEST_CASE("command names complete first on a line", "[completion]") {
  Session session(commandRegistry());
  CHECK(completeWord(session, "", "pair_sty").candidates == std::vector<std::string>{"pair_style"});
  CHECK(completeWord(session, "", "in").candidates == std::vector<std::string>{"include", "info"});
  CHECK(completeWord(session, "", "zzz").candidates.empty());
}

TEST_CASE("style names complete after the command that names them", "[completion]") {
  Session session(commandRegistry());
  CHECK(completeWord(session, "pair_style ", "s").candidates ==
        std::vector<std::string>{"sph", "sph/heatconduction", "sph/idealgas", "sph/lj",
                                 "sph/rhosum", "sph/taitwater", "sph/taitwater/morris"});
  CHECK(completeWord(session, "pair_style ", "sph/h").candidates ==
        std::vector<std::string>{"sph/heatconduction"});
  CHECK(completeWord(session, "help ", "pair_s").candidates ==
        std::vector<std::string>{"pair_style"});
  CHECK(completeWord(session, "fix 1 ", "a").candidates == std::vector<std::string>{"all"});
  CHECK(completeWord(session, "info ", "p").candidates ==
        std::vector<std::string>{"pairs", "particles"});
}

TEST_CASE("variable names complete after v_ and ${", "[completion]") {
  Session session(commandRegistry());
  Variable v;
  v.values = {"1"};
  session.variables().define("height", v);
  session.variables().define("h0", v);
  CHECK(completeWord(session, "print $(2*", "v_he").candidates ==
        std::vector<std::string>{"v_height"});
  const Completion braces = completeWord(session, "print ${", "h");
  CHECK(braces.candidates == std::vector<std::string>{"h0", "height"});
  CHECK(braces.appendAfter == '}');
  CHECK(completeWord(session, "next ", "").candidates == std::vector<std::string>{"h0", "height"});
}

TEST_CASE("file names are left to readline where a command takes a file", "[completion]") {
  Session session(commandRegistry());
  for (const char* before :
       {"include ", "log ", "read_data ", "read_restart ", "write_data ", "write_restart ",
        "write_dump all vtu ", "restart 100 ", "dump d all custom 10 "}) {
    INFO(before);
    CHECK(completeWord(session, before, "sc").wantsFileName);
  }
  CHECK_FALSE(completeWord(session, "", "sc").wantsFileName);
  CHECK_FALSE(completeWord(session, "dump d all custom ", "1").wantsFileName);
}

TEST_CASE("thermo keywords and dump fields complete", "[completion]") {
  Session session(commandRegistry());
  CHECK(completeWord(session, "thermo_style ", "").candidates ==
        std::vector<std::string>{"custom", "one"});
  CHECK(completeWord(session, "thermo_style custom ", "ste").candidates ==
        std::vector<std::string>{"step"});
  CHECK(completeWord(session, "thermo_style custom step ke ", "rho").candidates ==
        std::vector<std::string>{"rhomax", "rhomin"});
  CHECK(completeWord(session, "dump d all custom 10 out.txt id ", "v").candidates ==
        std::vector<std::string>{"vx", "vy", "vz"});
  CHECK(completeWord(session, "dump d all custom 10 out.txt id ", "xu").candidates ==
        std::vector<std::string>{"xu"});
  CHECK(completeWord(session, "dump d all custom 10 out.txt id ", "den").candidates ==
        std::vector<std::string>{"density"});
}

TEST_CASE("existing IDs complete where a command expects them", "[completion]") {
  Session session(commandRegistry());
  std::istringstream script(
      "region tank block 0 1 0 1 0 1 units box\nregion tap sphere 0 0 0 1 units box\n"
      "create_box 1 tank\nfix flow all addforce 1 0 0\nfix fall all gravity 9.81 vector 0 0 -1\n"
      "compute rmax all reduce max rho\n");
  session.log().setScreen(false);
  session.interpreter().runStream(script, "setup");
  CHECK(completeWord(session, "unfix ", "f").candidates ==
        std::vector<std::string>{"fall", "flow"});
  CHECK(completeWord(session, "create_atoms 1 region ", "ta").candidates ==
        std::vector<std::string>{"tank", "tap"});
  CHECK(completeWord(session, "uncompute ", "").candidates == std::vector<std::string>{"rmax"});
  CHECK(completeWord(session, "thermo_style custom step ", "c_r").candidates ==
        std::vector<std::string>{"c_rmax"});
  CHECK(completeWord(session, "thermo_style custom step ", "f_f").candidates ==
        std::vector<std::string>{"f_fall", "f_flow"});
  // Groups wherever a command takes one.
  session.interpreter().executeLine("group fluid region tank");
  session.interpreter().executeLine("group far region tap");
  const std::vector<std::string> fGroups{"far", "fluid"};
  for (const char* line : {"set group ", "delete_atoms group ", "group both union ",
                           "group both subtract all ", "write_dump ", "velocity "}) {
    INFO(line);
    CHECK(completeWord(session, line, "f").candidates == fGroups);
  }
  CHECK(completeWord(session, "set ", "").candidates ==
        std::vector<std::string>{"atom", "group", "region", "type"});
  CHECK(completeWord(session, "delete_atoms ", "").candidates ==
        std::vector<std::string>{"group", "region"});
  CHECK(completeWord(session, "group g ", "").candidates ==
        std::vector<std::string>{"clear", "delete", "empty", "id", "intersect", "region",
                                 "subtract", "type", "union"});
  // Regions: in union and intersect, and `region ID delete`.
  CHECK(completeWord(session, "region both union 2 ", "ta").candidates ==
        std::vector<std::string>{"tank", "tap"});
  CHECK(completeWord(session, "region tap ", "d").candidates == std::vector<std::string>{"delete"});
  CHECK(completeWord(session, "region tap ", "c").candidates ==
        std::vector<std::string>{"cone", "cylinder"});
  // compute_modify's one compute, and compute reduce's modes and inputs.
  CHECK(completeWord(session, "compute_modify ", "").candidates ==
        std::vector<std::string>{"thermo_temp"});
  CHECK(completeWord(session, "compute m all reduce ", "m").candidates ==
        std::vector<std::string>{"max", "min"});
  CHECK(completeWord(session, "compute m all reduce max ", "rh").candidates ==
        std::vector<std::string>{"rho"});
  // Fields: dump vtu takes the 3-vectors, dump custom and write_dump custom the components.
  CHECK(completeWord(session, "dump d all vtu 10 out/d_*.vtu ", "ve").candidates ==
        std::vector<std::string>{"velocity"});
  CHECK(completeWord(session, "write_dump all custom out/d.txt ", "v").candidates ==
        std::vector<std::string>{"vx", "vy", "vz"});
  CHECK(completeWord(session, "write_dump all ", "").candidates ==
        std::vector<std::string>{"custom", "vtu"});
}
