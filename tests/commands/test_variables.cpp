// The variable command: each style, redefinition rules, evaluation through the session.
#include <catch2/catch.hpp>

#include "test_session.h"

using sph::test::TestSession;

TEST_CASE("index variables step through their values with next", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(t.run("variable a index x y\nprint $a\nnext a\nprint ${a}\nnext a\n"));
  CHECK(t.output() == "x\ny\n");
  CHECK(t.session().variables().find("a") == nullptr);  // exhausted: deleted
}

TEST_CASE("loop variables count, with and without pad", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable i loop 3\nprint $i\nnext i\nprint $i\n"
            "variable j loop 8 10 pad\nprint $j\nnext j\nnext j\nprint $j\n"));
  CHECK(t.output() == "1\n2\n08\n10\n");
}

TEST_CASE("equal variables are evaluated each time they are used", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable h equal 0.001\nvariable c equal 2*v_h\nprint ${c}\n"
            "variable h equal 0.5\nprint ${c}\nprint $(v_c*10:%.2f)\n"));
  CHECK(t.output() == "0.002\n1\n10.00\n");
}

TEST_CASE("string variables and index variables that hold numbers", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable s string hello world\nvariable n index 4\nprint \"${s}!\"\n"
            "print $(v_n^2)\n"));
  CHECK(t.output() == "hello world!\n16\n");
  CHECK(t.errorOf("print $(v_s+1)") ==
        "ERROR: in expression 'v_s+1': variable 'v_s' is not a number ('hello world') "
        "(in.test:1)");
}

TEST_CASE("index and loop variables are not redefined; equal and string are", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable a index 1\nvariable a index 2\nprint $a\n"
            "variable s string one\nvariable s string two\nprint $s\n"));
  CHECK(t.output() == "1\ntwo\n");
  CHECK(t.errorOf("variable a equal 3") ==
        "ERROR: variable: 'a' is already a index variable; delete it before defining it as equal "
        "(in.test:1)");
  REQUIRE_FALSE(t.run("variable a delete\nvariable a equal 3\nprint $a\n"));
  CHECK(t.output() == "3\n");
}

TEST_CASE("atom variables parse now and evaluate per particle", "[variables]") {
  TestSession t;
  auto& particles = t.session().system().particles;
  particles.addOwned(1, 1, sph::Vec3(1, 0, 0), 2.0, 1000.0);
  particles.addOwned(2, 1, sph::Vec3(3, 0, 0), 2.0, 1000.0);
  REQUIRE_FALSE(t.run("variable k equal 10\nvariable f atom x*v_k+mass\n"));
  const auto* f = t.session().variables().find("f");
  REQUIRE(f);
  auto& host = t.session().expressionHost();
  CHECK(f->expression->evaluateAt(host, 0) == 12.0);
  CHECK(f->expression->evaluateAt(host, 1) == 32.0);
  CHECK(t.errorOf("print ${f}").rfind("ERROR: substitution: 'f' is an atom-style variable", 0) ==
        0);
  CHECK(t.errorOf("variable g atom x+") ==
        "ERROR: variable: bad expression 'x+': expected a number, a name or '(' but found end "
        "of expression (at character 3) (in.test:1)");
}

TEST_CASE("group functions and reductions see the particles", "[variables]") {
  TestSession t;
  auto& particles = t.session().system().particles;
  particles.addOwned(1, 1, sph::Vec3(0, 0, 0), 1.0, 1000.0);
  particles.addOwned(2, 1, sph::Vec3(2, 4, 0), 3.0, 1010.0);
  particles.v[1] = sph::Vec3(2, 0, 0);
  REQUIRE_FALSE(
      t.run("print \"$(count(all)) $(mass(all)) $(xcm(all,x)) $(ke(all)) "
            "$(bound(all,ymax)) $(reduce(max,all,rho)) $(reduce(avg,all,x)) "
            "$(vcm(all,x)) $(atoms) $(ke)\"\n"));
  CHECK(t.output() == "2 4 1.5 6 4 1010 1 1.5 2 6\n");
  CHECK(t.errorOf("print $(count(fluid))") ==
        "ERROR: in expression 'count(fluid)': unknown group 'fluid' (in.test:1)");
}

TEST_CASE("a variable that refers to itself is an error, not a crash", "[variables]") {
  TestSession t;
  REQUIRE_FALSE(t.run("variable a equal v_b+1\nvariable b equal v_a\n"));
  CHECK(t.errorOf("print $(v_a)") ==
        "ERROR: in expression 'v_a': variable 'a' refers to itself (in.test:1)");
}
