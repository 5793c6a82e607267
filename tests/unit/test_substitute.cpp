// $-substitution and number formats.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "shell/substitute.h"

using namespace sph;

namespace {
SubstitutionRules rules() {
  SubstitutionRules r;
  r.variable = [](const std::string& name) -> std::string {
    if (name == "a") return "1";
    if (name == "long") return "value";
    throw InputError("substitution: undefined variable '" + name + "'");
  };
  r.immediate = [](const std::string& e, const std::string& f) { return "[" + e + "|" + f + "]"; };
  return r;
}
}  // namespace

TEST_CASE("${name}, $x and $(expr) are substituted outside quotes", "[substitute]") {
  CHECK(substituteVariables("x $a ${long} y", rules()) == "x 1 value y");
  CHECK(substituteVariables("$(2*v_h)", rules()) == "[2*v_h|]");
  CHECK(substituteVariables("$(v_h:%.3g)", rules()) == "[v_h|%.3g]");
  CHECK(substituteVariables("$(max(1,(2+3)))", rules()) == "[max(1,(2+3))|]");
  CHECK(substituteVariables("print \"$a\" '${long}' $a", rules()) == "print \"$a\" '${long}' 1");
  CHECK(substituteVariables("no dollars", rules()) == "no dollars");
}

TEST_CASE("bad substitutions point at the $", "[substitute]") {
  const auto columnOf = [](const std::string& line) -> long {
    try {
      substituteVariables(line, rules());
    } catch (const InputError& e) {
      return e.column();
    }
    return -2;
  };
  CHECK(columnOf("print ${nope}") == 6);
  CHECK(columnOf("print $(1+2") == 6);
  CHECK(columnOf("a ${abc") == 2);
  CHECK(columnOf("a $ b") == 2);
  CHECK_THROWS_WITH(substituteVariables("a ${b", rules()), "substitution: missing '}' after '${'");
  CHECK_THROWS_WITH(substituteVariables("a ${}", rules()), "substitution: empty name in '${}'");
  CHECK_THROWS_WITH(substituteVariables("a ${zz}", rules()),
                    "substitution: undefined variable 'zz'");
}

TEST_CASE("numbers are formatted shortest by default or with a printf format", "[substitute]") {
  CHECK(formatNumber(0.002, "") == "0.002");
  CHECK(formatNumber(1.0 / 3.0, "") == "0.3333333333333333");
  // A count computed in floating point is the count, as LAMMPS's %.15g has it (its
  // water_collapse.lmp runs 15/dt steps); nothing else is rounded.
  CHECK(formatNumber(15.0 / (0.1 * 0.03 / 10.0), "") == "50000");
  CHECK(formatNumber(-15.0 / (0.1 * 0.03 / 10.0), "") == "-50000");
  CHECK(formatNumber(0.1 + 0.2, "") == "0.30000000000000004");
  CHECK(formatNumber(3.0000000000001, "") == "3.0000000000001");
  CHECK(formatNumber(1e-3, "%.3e") == "1.000e-03");
  CHECK(formatNumber(3.14159, "%8.2f") == "    3.14");
  CHECK(formatNumber(42, "x=%g m") == "x=42 m");
  for (const char* bad : {"%d", "%s", "%.3g %g", "abc", "%", "%5"}) {
    INFO(bad);
    CHECK_THROWS_AS(formatNumber(1.0, bad), InputError);
  }
}
