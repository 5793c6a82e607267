// echo none|screen|log|both
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "none, screen, log or both");
  const size_t mode =
      args.choice(1, {"none", "screen", "log", "both"}, "none, screen, log or both");
  session.interpreter().setEcho(static_cast<EchoMode>(mode));
}
}  // namespace

Entry echoEntry() {
  return {
      EntryKind::Command,
      "echo",
      "echo commands as they are read",
      "echo none|screen|log|both",
      R"help(Chooses where each input line is echoed as it is read: nowhere, on the screen, in the
log file (the default) or both. Same as the -echo command-line flag.

As LAMMPS's echo, whose default is log too.

Example:
  echo screen)help",
      run};
}

}  // namespace sph::commands
