// dump_modify ID every N | first yes|no ...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "ID every N | first yes|no ...");
  Dump* dump = session.system().findDump(args[1]);
  if (!dump) args.fail(1, "an existing dump ID");
  int every = dump->every();
  bool first = dump->first();
  for (size_t i = 2; i < args.size(); i += 2) {
    if (args.choice(i, {"every", "first"}, "every or first") == 0) {
      every = dumpEvery(args, i + 1);
    } else {
      first = args.choice(i + 1, {"no", "yes"}, "yes or no after first") == 1;
    }
  }
  dump->setEvery(every);
  if (first != dump->first()) dump->setFirst(first);
}
}  // namespace

Entry dumpModifyEntry() {
  return {EntryKind::Command,
          "dump_modify",
          "change a dump's settings",
          "dump_modify ID every N | first yes|no ...",
          R"help(Changes how an existing dump writes.

Arguments:
  ID         a dump ID given to `dump`
  every N    write on the steps that are multiples of N (a positive integer) from now on
  first yes  also write a snapshot at the start of the next run whatever its step (as
             LAMMPS's first yes; a step that is a multiple of N is written anyway)
  first no   only the multiples of N (the default)

Example:
  dump movie all vtu 100 out/fluid_*.vtu
  dump_modify movie every 500
  dump_modify movie first yes)help",
          run};
}

}  // namespace sph::commands
