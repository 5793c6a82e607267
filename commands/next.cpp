// next V1 [V2 ...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "one or more index or loop variable names");
  for (size_t i = 1; i < args.size(); ++i) {
    const Variable* v = session.variables().find(args[i]);
    if (!v) args.fail(i, "an existing index or loop variable");
    if (v->style != VariableStyle::Index && v->style != VariableStyle::Loop) {
      args.fail(i, fmt::format("an index or loop variable ('{}' is {})", args[i],
                               variableStyleName(v->style)));
    }
  }
  bool exhausted = false;
  for (size_t i = 1; i < args.size(); ++i) exhausted |= !session.variables().advance(args[i]);
  if (exhausted) {
    for (size_t i = 1; i < args.size(); ++i) session.variables().remove(args[i]);
    session.interpreter().skipNextJump();
  }
}
}  // namespace

Entry nextEntry() {
  return {EntryKind::Command,
          "next",
          "move index or loop variables to their next value",
          "next V1 [V2 ...]",
          R"help(Moves each named index or loop variable to its next value. When any of them has no
more values, all of them are deleted and the next `jump` is skipped, which ends a loop.

As LAMMPS's next.

Example:
  variable i loop 3
  label again
  print "pass $i"
  next i
  jump SELF again)help",
          run};
}

}  // namespace sph::commands
