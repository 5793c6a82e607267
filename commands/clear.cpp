// clear
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 0, 0, "no arguments");
  session.clear();
}
}  // namespace

Entry clearEntry() {
  return {EntryKind::Command,
          "clear",
          "delete the scene and start again",
          "clear",
          R"help(Deletes the particles, box, styles and settings and returns sph to the state it
started in, so a new scene can be set up in the same script. Variables, the log file and echo
are kept, as in LAMMPS.

Example:
  clear)help",
          run};
}

}  // namespace sph::commands
