// jump FILE|SELF [LABEL]
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 2, "FILE|SELF [LABEL]");
  std::optional<std::string> label;
  if (args.size() == 3) label = args[2];
  session.interpreter().jump(args[1], label);
}
}  // namespace

Entry jumpEntry() {
  return {EntryKind::Command,
          "jump",
          "continue reading at a label or in another file",
          "jump FILE|SELF [LABEL]",
          R"help(Continues reading commands from FILE (or, with SELF, the current script from its
start), skipping lines until `label LABEL` when LABEL is given. Together with `next` this
makes loops; when `next` runs out of values the following jump is skipped and the loop ends.
SELF also works for a script piped to stdin, since sph keeps the lines it has read.

As LAMMPS's jump, except that LAMMPS cannot jump SELF in a script read from stdin.

Examples:
  jump SELF loop
  jump in.part2)help",
          run};
}

}  // namespace sph::commands
