// if "COND" then "CMD" ... [elif "COND" "CMD" ...] [else "CMD" ...]
#include <fmt/format.h>

#include <cctype>
#include <optional>
#include <string_view>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
// The end of a word [A-Za-z_][A-Za-z0-9_./:-]* that starts at `pos`, or `pos` itself where
// none starts there.
size_t wordEnd(const std::string& s, size_t pos) {
  auto isLetter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (pos >= s.size() || !isLetter(s[pos])) return pos;
  size_t end = pos + 1;
  while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) ||
                            std::string_view("_./:-").find(s[end]) != std::string_view::npos)) {
    ++end;
  }
  return end;
}

size_t skipSpace(const std::string& s, size_t pos) {
  while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
  return pos;
}

// LAMMPS's if compares two words as strings when they are not numbers: `if "${mode} == fast"`.
// A condition of the form WORD == WORD or WORD != WORD where neither word is a number, a
// thermo keyword or a v_/c_ reference is such a comparison; anything else is an expression.
std::optional<bool> stringComparison(Session& session, const std::string& condition) {
  const size_t aBegin = skipSpace(condition, 0), aEnd = wordEnd(condition, aBegin);
  const size_t op = skipSpace(condition, aEnd);
  const bool comparison =
      condition.compare(op, 2, "==") == 0 || condition.compare(op, 2, "!=") == 0;
  if (aEnd == aBegin || !comparison) return std::nullopt;
  const size_t bBegin = skipSpace(condition, op + 2), bEnd = wordEnd(condition, bBegin);
  if (bEnd == bBegin || skipSpace(condition, bEnd) != condition.size()) return std::nullopt;
  auto isString = [&](const std::string& w) {
    return w.rfind("v_", 0) != 0 && w.rfind("c_", 0) != 0 &&
           !session.expressionHost().keyword(w).has_value();
  };
  const std::string a = condition.substr(aBegin, aEnd - aBegin);
  const std::string b = condition.substr(bBegin, bEnd - bBegin);
  if (!isString(a) || !isString(b)) return std::nullopt;
  return (a == b) == (condition[op] == '=');
}

struct Branch {
  std::optional<size_t> condition;  // word index of the condition; none for else
  std::vector<size_t> commands;     // word indices of the commands
};

void run(Session& session, const Args& args) {
  args.expectCount(1, 3, -1,
                   "\"COND\" then \"CMD\" ... [elif \"COND\" \"CMD\" ...] [else \"CMD\" ...]");
  if (args[2] != "then") args.fail(2, "then");
  // Check the whole structure before evaluating anything.
  std::vector<Branch> branches{{1, {}}};
  for (size_t i = 3; i < args.size(); ++i) {
    if (args[i] == "elif") {
      if (branches.back().commands.empty()) args.fail(i, "a command before elif");
      if (!branches.back().condition) args.fail(i, "nothing after the else commands");
      args.word(i + 1, "a condition after elif");
      branches.push_back({i + 1, {}});
      ++i;
    } else if (args[i] == "else") {
      if (branches.back().commands.empty()) args.fail(i, "a command before else");
      if (!branches.back().condition) args.fail(i, "one else at most");
      branches.push_back({std::nullopt, {}});
    } else {
      branches.back().commands.push_back(i);
    }
  }
  if (branches.back().commands.empty()) {
    args.fail(args.size(), branches.back().condition ? "a command" : "a command after else");
  }
  for (const Branch& branch : branches) {
    if (branch.condition) {
      const std::string condition = session.substitute(args[*branch.condition]);
      const auto strings = stringComparison(session, condition);
      if (strings ? !*strings : session.evaluate(condition) == 0.0) continue;
    }
    for (size_t i : branch.commands) session.interpreter().executeLine(args[i]);
    return;
  }
}
}  // namespace

Entry ifEntry() {
  return {EntryKind::Command,
          "if",
          "run commands when a condition holds",
          "if \"COND\" then \"CMD\" ... [elif \"COND\" \"CMD\" ...] [else \"CMD\" ...]",
          R"help(Evaluates COND as an expression (non-zero is true) and runs the commands after
`then`, else those of the first `elif` whose condition holds, else those after `else`. Put
each condition and command in quotes; variables inside them are substituted when the if
runs. Commands may themselves be quoted if, print or jump lines. Two words that are not
numbers, thermo keywords or v_/c_ names compare as strings with == and !=, as in LAMMPS.

Examples:
  if "${a} > 2" then "print 'big'" else "print 'small'"
  if "step >= 1000 && v_rhomax > 1010" then "jump SELF done"
  if "$i == 1" then "print one" elif "$i == 2" "print two" else "print many"
  if "${init} == hydrostatic" then "set group all density v_rho_hydro")help",
          run};
}

}  // namespace sph::commands
