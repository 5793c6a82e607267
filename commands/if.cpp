// if "COND" then "CMD" ... [elif "COND" "CMD" ...] [else "CMD" ...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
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
      if (session.evaluate(condition) == 0.0) continue;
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
runs. Commands may themselves be quoted if, print or jump lines.

Examples:
  if "${a} > 2" then "print 'big'" else "print 'small'"
  if "step >= 1000 && v_rhomax > 1010" then "jump SELF done"
  if "$i == 1" then "print one" elif "$i == 2" "print two" else "print many")help",
          run};
}

}  // namespace sph::commands
