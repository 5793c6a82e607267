// variable NAME index|loop|equal|string|atom|delete ...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/error.h"
#include "core/variables.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
std::string joinFrom(const Args& args, size_t first) {
  std::string out;
  for (size_t i = first; i < args.size(); ++i) out += (i > first ? " " : "") + args[i];
  return out;
}

// Parses an expression now so that a typo is reported where the variable is defined.
Expression parseExpressionWord(const Args& args, size_t i) {
  const std::string text = joinFrom(args, i);
  try {
    return Expression::parse(text);
  } catch (const ExpressionError& e) {
    args.failWith(i, fmt::format("bad expression '{}': {} (at character {})", text, e.what(),
                                 e.position() + 1));
  }
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "NAME STYLE [VALUES...]");
  const std::string& name = args[1];
  if (!isVariableName(name)) args.fail(1, "a variable name of letters, digits and _");
  size_t style =
      args.choice(2, {"index", "loop", "equal", "string", "atom", "delete", "universe", "uloop"},
                  "a variable style (index, loop, equal, string, atom, delete, "
                  "universe or uloop)");
  // With one partition (sph runs one), LAMMPS's universe is index and uloop is loop N.
  const bool universe = style >= 6;
  if (style == 7) {
    args.expectCount(3, 1, 2, "N [pad] after uloop");
    if (args.size() == 5 && args[4] != "pad") args.fail(4, "pad or nothing after uloop N");
  }
  if (universe) style -= 6;
  Variable v;
  v.definition = joinFrom(args, 2);
  switch (style) {
    case 0:  // index V1 V2 ...
      args.expectCount(3, 1, -1, fmt::format("at least one value after {}", args[2]));
      v.style = VariableStyle::Index;
      v.values.assign(args.words().begin() + 3, args.words().end());
      break;
    case 1: {  // loop N [pad] | loop N1 N2 [pad]
      args.expectCount(3, 1, 3, "loop N [pad] or loop N1 N2 [pad]");
      v.style = VariableStyle::Loop;
      size_t end = args.size();
      if (args[end - 1] == "pad") v.pad = true, --end;
      if (end == 4) {
        v.loopFirst = 1;
        v.loopLast = args.positiveInteger(3, "N, a positive number of loop values");
      } else if (end == 5) {
        v.loopFirst = args.integer(3, "N1, the first integer of the loop");
        v.loopLast = args.integer(4, "N2, the last integer of the loop");
        if (v.loopLast < v.loopFirst) args.fail(4, fmt::format("N2 >= N1 = {}", v.loopFirst));
      } else {
        args.fail(end - 1, "loop N [pad] or loop N1 N2 [pad]");
      }
      break;
    }
    case 2:  // equal EXPR
    case 4:  // atom EXPR
      args.expectCount(3, 1, -1, "an expression");
      v.style = style == 2 ? VariableStyle::Equal : VariableStyle::Atom;
      v.expression = parseExpressionWord(args, 3);
      break;
    case 3:  // string TEXT
      args.expectCount(3, 1, -1, "a text after string");
      v.style = VariableStyle::String;
      v.values = {joinFrom(args, 3)};
      break;
    case 5:  // delete
      args.expectCount(3, 0, 0, "nothing after delete");
      session.variables().remove(name);
      return;
  }
  session.variables().define(name, std::move(v));
}
}  // namespace

Entry variableEntry() {
  return {EntryKind::Command,
          "variable",
          "define or delete a variable",
          "variable NAME index V1 V2 ... | loop N [pad] | loop N1 N2 [pad] | equal EXPR | "
          "string TEXT | atom EXPR | delete | universe V1 V2 ... | uloop N [pad]",
          R"help(Defines the variable NAME (letters, digits and _), used as ${NAME}, $N (one-letter
names), v_NAME in expressions, or $(EXPR) for an expression evaluated on the spot.

Styles:
  index V1 V2 ...    a list of texts; ${NAME} is the current one, `next NAME` moves on
  loop N [pad]       the integers 1..N; with pad, zero-padded to the width of N
  loop N1 N2 [pad]   the integers N1..N2
  equal EXPR         a formula, evaluated each time it is used
  string TEXT        a text (several words are joined with single spaces)
  atom EXPR          a formula evaluated for every particle, with the particle fields
                     x y z vx vy vz rho p e mass id type; used as v_NAME by set and velocity
  delete             removes the variable (no error if it does not exist)
  universe V1 V2 ... LAMMPS's values shared among partitions (-partition); sph runs one
                     partition, for which LAMMPS's universe is index: so is sph's
  uloop N [pad]      likewise loop N [pad]

As in LAMMPS, defining an index or loop variable that already exists does nothing, so a
-var NAME ... on the command line takes precedence over the script; equal, string and atom
variables are replaced. A variable cannot change its style without being deleted first.

Expressions: numbers, + - * / % ^ (power, right-associative, binds tighter than unary -),
comparisons < <= > >= == != and && || ! (giving 1 or 0), parentheses; functions sqrt exp
ln log (base 10) abs sin cos tan asin acos atan atan2(y,x) floor ceil round min(a,b)
max(a,b); constants PI, true/yes/on (1), false/no/off (0); v_NAME; thermo keywords step
time dt atoms ke; group functions count(G) mass(G) ke(G) xcm(G,x|y|z) vcm(G,x|y|z)
bound(G,xmin|xmax|ymin|ymax|zmin|zmax); reduce(max|min|avg|sum,G,FIELD) with FIELD one of
x y z vx vy vz rho p e mass.

Examples:
  variable h equal 0.001
  variable cutoff equal 2*v_h
  variable run index a b c
  variable i loop 10
  variable name string dambreak
  variable vx0 atom "0.1*sin(2*PI*y)")help",
          run};
}

}  // namespace sph::commands
