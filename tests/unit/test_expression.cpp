#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/expression.h"

using sph::Expression;
using sph::ExpressionError;
using sph::ExpressionHost;
using sph::GroupFunction;
using sph::ParticleField;
using sph::ReduceOp;

namespace {

// A host that answers from tables and records every call it gets.
class FakeHost : public ExpressionHost {
 public:
  struct GroupCall {
    GroupFunction fn;
    std::string group;
    std::string arg;
  };
  struct ReduceCall {
    ReduceOp op;
    std::string group;
    ParticleField field;
  };

  std::map<std::string, double> variables;
  std::map<std::string, std::vector<double>> atomVariables;
  std::map<std::string, double> keywords;
  std::map<ParticleField, std::vector<double>> fields;
  double groupResult = 21.0;
  double reduceResult = 4.5;

  std::vector<std::string> variableCalls;
  std::vector<std::pair<std::string, size_t>> variableAtCalls;
  std::vector<GroupCall> groupCalls;
  std::vector<ReduceCall> reduceCalls;
  std::vector<std::pair<ParticleField, size_t>> fieldCalls;

  double variable(const std::string& name) override {
    variableCalls.push_back(name);
    return variables.at(name);
  }
  double variableAt(const std::string& name, size_t i) override {
    variableAtCalls.emplace_back(name, i);
    return atomVariables.at(name).at(i);
  }
  std::optional<double> keyword(const std::string& name) override {
    auto it = keywords.find(name);
    if (it == keywords.end()) return std::nullopt;
    return it->second;
  }
  double groupFunction(GroupFunction fn, const std::string& group,
                       const std::string& arg) override {
    groupCalls.push_back({fn, group, arg});
    return groupResult;
  }
  double reduce(ReduceOp op, const std::string& group, ParticleField field) override {
    reduceCalls.push_back({op, group, field});
    return reduceResult;
  }
  double particleField(ParticleField field, size_t i) override {
    fieldCalls.emplace_back(field, i);
    return fields.at(field).at(i);
  }
};

double eval(std::string_view text) {
  FakeHost host;
  return Expression::parse(text).evaluate(host);
}

struct ValueCase {
  const char* text;
  double value;
};

void checkValues(const std::vector<ValueCase>& cases) {
  for (const auto& c : cases) {
    INFO("expression: " << c.text);
    CHECK(eval(c.text) == Approx(c.value).margin(1e-12));
  }
}

struct ErrorCase {
  const char* text;
  const char* message;
  size_t position;
};

// Parses (and, when `evaluate`, evaluates) each case and checks the error it throws.
void checkErrors(const std::vector<ErrorCase>& cases, bool evaluate, FakeHost& host) {
  for (const auto& c : cases) {
    INFO("expression: '" << c.text << "'");
    bool threw = false;
    try {
      Expression e = Expression::parse(c.text);
      if (evaluate) e.evaluate(host);
    } catch (const ExpressionError& err) {
      threw = true;
      CHECK(std::string(err.what()) == c.message);
      CHECK(err.position() == c.position);
    }
    CHECK(threw);
  }
}

}  // namespace

TEST_CASE("expression: number literals", "[expression]") {
  checkValues({
      {"1", 1.0},
      {"2.5", 2.5},
      {".5", 0.5},
      {"1.", 1.0},
      {"1e-3", 1e-3},
      {"2.5E+4", 2.5e4},
      {"3e2", 300.0},
      {"  42  ", 42.0},
      {"0.000", 0.0},
  });
}

TEST_CASE("expression: precedence and associativity", "[expression]") {
  checkValues({
      {"1+2*3", 7.0},       {"(1+2)*3", 9.0},        {"2^3^2", 512.0},
      {"(2^3)^2", 64.0},    {"-2^2", -4.0},          {"(-2)^2", 4.0},
      {"2^-1", 0.5},        {"-2^-2", -0.25},        {"2*3^2", 18.0},
      {"10-4-3", 3.0},      {"64/4/2", 8.0},         {"7%4*2", 6.0},
      {"2*7%4", 2.0},       {"1 - -1", 2.0},         {"--3", 3.0},
      {"-3*-2", 6.0},       {"2*-3", -6.0},          {"+2", 2.0},
      {"1+2<4", 1.0},       {"2+3 == 5", 1.0},       {"1<2==1", 1.0},
      {"5 > 3 > 0", 1.0},   {"3 > 2 > 1", 0.0},      {"1 || 0 && 0", 1.0},
      {"0 && 1 || 1", 1.0}, {"1 < 2 && 3 > 4", 0.0}, {"!0+1", 2.0},
      {"!2^0", 0.0},        {"-(1+2)*2", -6.0},      {"((((3))))", 3.0},
  });
}

TEST_CASE("expression: arithmetic operators", "[expression]") {
  checkValues({
      {"2+3", 5.0},
      {"2-3", -1.0},
      {"2*3", 6.0},
      {"7/2", 3.5},
      {"7%3", 1.0},
      {"-7%3", -1.0},
      {"7.5%2", 1.5},
      {"2^10", 1024.0},
      {"4^0.5", 2.0},
      {"-5", -5.0},
  });
}

TEST_CASE("expression: comparisons and logic give 1 or 0", "[expression]") {
  checkValues({
      {"1<2", 1.0},  {"2<1", 0.0},  {"2<2", 0.0},   {"2<=2", 1.0},  {"3<=2", 0.0},
      {"2>1", 1.0},  {"1>2", 0.0},  {"2>2", 0.0},   {"2>=2", 1.0},  {"1>=2", 0.0},
      {"2==2", 1.0}, {"2==3", 0.0}, {"2!=3", 1.0},  {"2!=2", 0.0},  {"1&&1", 1.0},
      {"1&&0", 0.0}, {"0&&0", 0.0}, {"5&&-2", 1.0}, {"0||0", 0.0},  {"0||3", 1.0},
      {"2||0", 1.0}, {"!0", 1.0},   {"!1", 0.0},    {"!-2.5", 0.0}, {"!!7", 1.0},
  });
}

TEST_CASE("expression: && and || only evaluate what they need", "[expression]") {
  FakeHost host;
  CHECK(Expression::parse("0 && v_unset").evaluate(host) == 0.0);
  CHECK(Expression::parse("1 || 1/0").evaluate(host) == 1.0);
  CHECK(host.variableCalls.empty());
}

TEST_CASE("expression: functions", "[expression]") {
  checkValues({
      {"sqrt(16)", 4.0},
      {"exp(1)", std::exp(1.0)},
      {"ln(exp(2))", 2.0},
      {"log(1000)", 3.0},
      {"abs(-3.5)", 3.5},
      {"abs(2)", 2.0},
      {"sin(PI/2)", 1.0},
      {"cos(PI)", -1.0},
      {"tan(PI/4)", 1.0},
      {"asin(1)", std::asin(1.0)},
      {"acos(0)", std::acos(0.0)},
      {"atan(1)", std::atan(1.0)},
      {"atan2(1, -1)", std::atan2(1.0, -1.0)},
      {"atan2(-1, 0)", -std::acos(0.0)},
      {"floor(2.7)", 2.0},
      {"floor(-2.2)", -3.0},
      {"ceil(2.2)", 3.0},
      {"ceil(-2.7)", -2.0},
      {"round(2.5)", 3.0},
      {"round(-2.5)", -3.0},
      {"round(2.4)", 2.0},
      {"min(2, 3)", 2.0},
      {"min(3, -2)", -2.0},
      {"max(2, 3)", 3.0},
      {"max(-3, -2)", -2.0},
      {"sqrt(9) + max(1+1, 2*3)", 9.0},
      {" sqrt ( 4 ) ", 2.0},
  });
}

TEST_CASE("expression: constants", "[expression]") {
  checkValues({
      {"PI", 3.14159265358979323846},
      {"2*PI", 6.28318530717958647692},
      {"true", 1.0},
      {"yes", 1.0},
      {"on", 1.0},
      {"false", 0.0},
      {"no", 0.0},
      {"off", 0.0},
      {"on && !off", 1.0},
  });
}

TEST_CASE("expression: group functions reach the host with their arguments", "[expression]") {
  struct Case {
    const char* text;
    GroupFunction fn;
    const char* group;
    const char* arg;
  };
  const std::vector<Case> cases = {
      {"count(all)", GroupFunction::Count, "all", ""},
      {"mass(fluid)", GroupFunction::Mass, "fluid", ""},
      {"ke(wall_2)", GroupFunction::Ke, "wall_2", ""},
      {"xcm(all,x)", GroupFunction::Xcm, "all", "x"},
      {"xcm( all , y )", GroupFunction::Xcm, "all", "y"},
      {"vcm(fluid,z)", GroupFunction::Vcm, "fluid", "z"},
      {"bound(all,xmin)", GroupFunction::Bound, "all", "xmin"},
      {"bound(all,ymax)", GroupFunction::Bound, "all", "ymax"},
      {"bound(box,zmax)", GroupFunction::Bound, "box", "zmax"},
      {"count(2d)", GroupFunction::Count, "2d", ""},
  };
  for (const auto& c : cases) {
    INFO("expression: " << c.text);
    FakeHost host;
    host.groupResult = 21.0;
    CHECK(Expression::parse(c.text).evaluate(host) == 21.0);
    REQUIRE(host.groupCalls.size() == 1);
    CHECK(host.groupCalls[0].fn == c.fn);
    CHECK(host.groupCalls[0].group == c.group);
    CHECK(host.groupCalls[0].arg == c.arg);
  }

  FakeHost host;
  host.groupResult = 21.0;
  CHECK(Expression::parse("2*count(all)+1").evaluate(host) == 43.0);
  CHECK_FALSE(Expression::parse("count(all)").usesParticleFields());
}

TEST_CASE("expression: reduce reaches the host; min/max stay plain functions", "[expression]") {
  struct Case {
    const char* text;
    ReduceOp op;
    const char* group;
    ParticleField field;
  };
  const std::vector<Case> cases = {
      {"reduce(max,fluid,rho)", ReduceOp::Max, "fluid", ParticleField::Rho},
      {"reduce(min, all, p)", ReduceOp::Min, "all", ParticleField::P},
      {"reduce(avg,all,vx)", ReduceOp::Avg, "all", ParticleField::VX},
      {"reduce(sum,wall,mass)", ReduceOp::Sum, "wall", ParticleField::Mass},
      {"reduce(sum,all,e)", ReduceOp::Sum, "all", ParticleField::E},
      {"reduce(max,all,z)", ReduceOp::Max, "all", ParticleField::Z},
  };
  for (const auto& c : cases) {
    INFO("expression: " << c.text);
    FakeHost host;
    host.reduceResult = 4.5;
    Expression e = Expression::parse(c.text);
    CHECK_FALSE(e.usesParticleFields());
    CHECK(e.evaluate(host) == 4.5);
    REQUIRE(host.reduceCalls.size() == 1);
    CHECK(host.reduceCalls[0].op == c.op);
    CHECK(host.reduceCalls[0].group == c.group);
    CHECK(host.reduceCalls[0].field == c.field);
  }

  FakeHost host;
  CHECK(Expression::parse("min(4, 7) + max(4, 7)").evaluate(host) == 11.0);
  CHECK(host.reduceCalls.empty());
}

TEST_CASE("expression: v_ references go to the host", "[expression]") {
  FakeHost host;
  host.variables = {{"a", 1.0}, {"b_2", 3.0}};
  Expression e = Expression::parse("v_a + 2*v_b_2");
  CHECK_FALSE(e.usesParticleFields());
  CHECK(e.evaluate(host) == 7.0);
  CHECK(host.variableCalls == std::vector<std::string>{"a", "b_2"});

  // Equal-style variables are looked up again at each evaluation.
  host.variables["a"] = 10.0;
  CHECK(e.evaluate(host) == 16.0);
  CHECK(host.variableCalls.size() == 4);
}

TEST_CASE("expression: thermo keywords go to the host", "[expression]") {
  FakeHost host;
  host.keywords = {{"step", 100.0}, {"dt", 0.5}};
  CHECK(Expression::parse("step*dt").evaluate(host) == 50.0);
}

TEST_CASE("expression: per-particle evaluation", "[expression]") {
  FakeHost host;
  host.fields[ParticleField::X] = {1.0, 2.0, 3.0};
  host.atomVariables["a"] = {10.0, 20.0, 30.0};
  Expression e = Expression::parse("2*x+v_a");
  CHECK(e.usesParticleFields());
  const std::vector<double> expected = {12.0, 24.0, 36.0};
  for (size_t i = 0; i < 3; ++i) CHECK(e.evaluateAt(host, i) == expected[i]);
  CHECK(host.variableCalls.empty());
  REQUIRE(host.variableAtCalls.size() == 3);
  CHECK(host.variableAtCalls[2] == std::make_pair(std::string("a"), size_t{2}));
  REQUIRE(host.fieldCalls.size() == 3);
  CHECK(host.fieldCalls[1] == std::make_pair(ParticleField::X, size_t{1}));
}

TEST_CASE("expression: every particle field by name", "[expression]") {
  const std::vector<std::pair<const char*, ParticleField>> names = {
      {"x", ParticleField::X},       {"y", ParticleField::Y},   {"z", ParticleField::Z},
      {"vx", ParticleField::VX},     {"vy", ParticleField::VY}, {"vz", ParticleField::VZ},
      {"rho", ParticleField::Rho},   {"p", ParticleField::P},   {"e", ParticleField::E},
      {"mass", ParticleField::Mass}, {"id", ParticleField::Id}, {"type", ParticleField::Type},
  };
  FakeHost host;
  double value = 1.0;
  for (const auto& [name, field] : names) host.fields[field] = {0.0, value++};
  value = 1.0;
  for (const auto& [name, field] : names) {
    INFO("field: " << name);
    Expression e = Expression::parse(name);
    CHECK(e.usesParticleFields());
    CHECK(e.evaluateAt(host, 1) == value++);
    CHECK(sph::particleFieldFromName(name) == field);
    CHECK(sph::particleFieldName(field) == name);
  }
  CHECK_FALSE(sph::particleFieldFromName("rh").has_value());
  CHECK_FALSE(sph::particleFieldFromName("").has_value());
}

TEST_CASE("expression: per-particle evaluation still reaches keywords and groups", "[expression]") {
  FakeHost host;
  host.fields[ParticleField::Mass] = {2.0, 3.0};
  host.keywords = {{"time", 0.25}};
  host.groupResult = 10.0;
  Expression e = Expression::parse("mass/mass(all) + time");
  CHECK(e.evaluateAt(host, 1) == Approx(0.55));
  REQUIRE(host.groupCalls.size() == 1);
  CHECK(host.groupCalls[0].fn == GroupFunction::Mass);
}

TEST_CASE("expression: parse errors give message and position", "[expression]") {
  FakeHost host;
  checkErrors(
      {
          {"", "empty expression", 0},
          {"   ", "empty expression", 0},
          {"1e-3x", "invalid number '1e-3x'", 0},
          {"2*1.2.3", "invalid number '1.2.3'", 2},
          {"1e", "invalid number '1e'", 0},
          {"1e+", "invalid number '1e+'", 0},
          {"3x", "invalid number '3x'", 0},
          {"1e999", "number '1e999' is out of range", 0},
          {"(1+2", "missing ')'", 4},
          {"(1 2)", "expected ')' but found '2'", 3},
          {"1+2)", "unexpected ')'", 3},
          {"1 2", "unexpected '2'", 2},
          {"1+", "expected a number, a name or '(' but found end of expression", 2},
          {"2^", "expected a number, a name or '(' but found end of expression", 2},
          {"-", "expected a number, a name or '(' but found end of expression", 1},
          {"*2", "expected a number, a name or '(' but found '*'", 0},
          {"()", "expected a number, a name or '(' but found ')'", 1},
          {"sqrt(2,)", "expected a number, a name or '(' but found ')'", 7},
          {"sqr(2)", "unknown function 'sqr'", 0},
          {"1 + foo(2)", "unknown function 'foo'", 4},
          {"x(1)", "unknown function 'x'", 0},
          {"sqrt(1,2)", "function 'sqrt' expects 1 argument but got 2", 0},
          {"atan2(1)", "function 'atan2' expects 2 arguments but got 1", 0},
          {"min()", "function 'min' expects 2 arguments but got 0", 0},
          {"sqrt(2", "missing ')'", 6},
          {"sqrt(1 2)", "expected ',' or ')' but found '2'", 7},
          {"xcm(all)", "function 'xcm' expects 2 arguments but got 1", 0},
          {"count(all,x)", "function 'count' expects 1 argument but got 2", 0},
          {"count()", "function 'count' expects 1 argument but got 0", 0},
          {"reduce(max,all)", "function 'reduce' expects 3 arguments but got 2", 0},
          {"xcm(all,w)", "invalid dimension 'w' in xcm(), expected x, y or z", 8},
          {"vcm(all, vx)", "invalid dimension 'vx' in vcm(), expected x, y or z", 9},
          {"bound(all,xlo)",
           "invalid bound 'xlo' in bound(), expected xmin, xmax, ymin, ymax, zmin or zmax", 10},
          {"reduce(mean,all,rho)",
           "invalid reduction 'mean' in reduce(), expected max, min, avg or sum", 7},
          {"reduce(max,all,id)",
           "invalid field 'id' in reduce(), expected x, y, z, vx, vy, vz, rho, p, e or mass", 15},
          {"reduce(max,all,foo)",
           "invalid field 'foo' in reduce(), expected x, y, z, vx, vy, vz, rho, p, e or mass", 15},
          {"count(", "expected a name in count() but found end of expression", 6},
          {"count(all", "missing ')'", 9},
          {"count(all+1)", "expected ',' or ')' in count() but found '+'", 9},
          {"1 = 2", "unexpected character '=' (use '==' to compare)", 2},
          {"1 & 2", "unexpected character '&' (use '&&')", 2},
          {"1 | 2", "unexpected character '|' (use '||')", 2},
          {"1 # 2", "unexpected character '#'", 2},
          {"v_", "missing variable name after 'v_'", 0},
      },
      false, host);
}

TEST_CASE("expression: evaluation errors give message and position", "[expression]") {
  FakeHost host;
  host.variables = {{"a", 1.0}, {"b", 0.0}};
  checkErrors(
      {
          {"1/0", "division by zero", 1},
          {"v_a / v_b", "division by zero", 4},
          {"5 % 0", "modulo by zero", 2},
          {"sqrt(-4)", "sqrt of a negative number (-4)", 0},
          {"1 + ln(0)", "ln of a non-positive number (0)", 4},
          {"log(-1)", "log of a non-positive number (-1)", 0},
          {"asin(2)", "asin of a number outside [-1, 1] (2)", 0},
          {"acos(-1.5)", "acos of a number outside [-1, 1] (-1.5)", 0},
          {"exp(1000)", "exp(1000) gives an infinite value", 0},
          {"10^400", "10 ^ 400 gives an infinite value", 2},
          {"1e308*10", "1e+308 * 10 gives an infinite value", 5},
          {"0^-1", "0 ^ -1 gives an infinite value", 1},
          {"(-8)^0.5", "-8 ^ 0.5 gives an undefined value (NaN)", 4},
      },
      true, host);
}

TEST_CASE("expression: particle fields are refused outside atom-style evaluation", "[expression]") {
  FakeHost host;
  checkErrors(
      {
          {"1 + x", "particle field 'x' can only be used in an atom-style variable", 4},
          {"0 && rho", "particle field 'rho' can only be used in an atom-style variable", 5},
          {"type*2", "particle field 'type' can only be used in an atom-style variable", 0},
      },
      true, host);
  CHECK(host.fieldCalls.empty());
}

TEST_CASE("expression: unknown names are an evaluation error", "[expression]") {
  FakeHost host;
  host.keywords = {{"step", 3.0}};
  // Parsing succeeds: only the host knows which keywords exist.
  Expression e = Expression::parse("step + foo");
  checkErrors({{"step + foo", "unknown name 'foo' in expression", 7},
               {"pi", "unknown name 'pi' in expression", 0}},
              true, host);
  host.keywords["foo"] = 4.0;
  CHECK(e.evaluate(host) == 7.0);
}

TEST_CASE("expression: copies share the parsed expression", "[expression]") {
  FakeHost host;
  Expression e = Expression::parse(" 1 + 2 ");
  Expression copy = e;
  CHECK(copy.text() == " 1 + 2 ");
  CHECK(copy.evaluate(host) == 3.0);
  CHECK(e.evaluate(host) == 3.0);

  Expression empty;
  CHECK_THROWS_AS(empty.evaluate(host), ExpressionError);
  empty = copy;
  CHECK(empty.evaluate(host) == 3.0);
}
