// log FILE|none [append]
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 2, "FILE|none [append]");
  bool append = false;
  if (args.size() == 3) append = args.choice(2, {"append"}, "append or nothing") == 0;
  if (args[1] == "none") {
    if (append) args.fail(2, "nothing after none");
    session.log().closeLogFile();
    return;
  }
  session.log().openLogFile(args[1], append);
}
}  // namespace

Entry logEntry() {
  return {
      EntryKind::Command,
      "log",
      "switch the log file",
      "log FILE|none [append]",
      R"help(Closes the current log file and writes the log to FILE from now on, replacing it, or
appending with `append`. `log none` stops logging. The default log is log.sph (see the -log
command-line flag).

As LAMMPS's log, whose default file is log.lammps.

Example:
  log log.dambreak append)help",
      run};
}

}  // namespace sph::commands
