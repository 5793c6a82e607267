// include FILE
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"
#include "shell/interpreter.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "one file name");
  session.interpreter().include(args[1]);
}
}  // namespace

Entry includeEntry() {
  return {
      EntryKind::Command,
      "include",
      "read commands from another file",
      "include FILE",
      R"help(Reads FILE and executes its commands as if they were typed here, then continues with
the next line. Includes may nest up to 32 deep (deeper is an error, as a file that includes
itself would be). An error inside FILE names FILE and its line.

As LAMMPS's include.

Example:
  include settings.sph)help",
      run};
}

}  // namespace sph::commands
