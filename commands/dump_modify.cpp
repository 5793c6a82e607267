// dump_modify ID every N [every N ...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "ID every N");
  Dump* dump = session.system().findDump(args[1]);
  if (!dump) args.fail(1, "an existing dump ID");
  int every = dump->every();
  for (size_t i = 2; i < args.size(); i += 2) {
    args.choice(i, {"every"}, "every");
    every = dumpEvery(args, i + 1);
  }
  dump->setEvery(every);
}
}  // namespace

Entry dumpModifyEntry() {
  return {EntryKind::Command,
          "dump_modify",
          "change a dump's settings",
          "dump_modify ID every N",
          R"help(Changes how an existing dump writes.

Arguments:
  ID         a dump ID given to `dump`
  every N    write on the steps that are multiples of N (a positive integer) from now on

Example:
  dump movie all vtu 100 out/fluid_*.vtu
  dump_modify movie every 500)help",
          run};
}

}  // namespace sph::commands
