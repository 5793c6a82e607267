// quit [STATUS] and its synonym exit [STATUS]
#include "app/session.h"
#include "commands/commands.h"
#include "core/error.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session&, const Args& args) {
  args.expectCount(1, 0, 1, "[STATUS]");
  int status = 0;
  if (args.size() == 2) {
    const auto value = args.nonNegativeInteger(1, "an exit status from 0 to 255");
    if (value > 255) args.fail(1, "an exit status from 0 to 255");
    status = static_cast<int>(value);
  }
  throw QuitRequest{status};
}

constexpr const char* kHelp = R"help(Ends sph at once with exit status STATUS (default 0); the log
is flushed and closed. `quit` and `exit` are the same command.

LAMMPS has quit [STATUS] and no exit; sph accepts both spellings.

Examples:
  quit
  if "v_err > 0.01" then "quit 2")help";
}  // namespace

Entry quitEntry() {
  return {EntryKind::Command, "quit", "end sph with an exit status", "quit [STATUS]", kHelp, run};
}

Entry exitEntry() {
  return {EntryKind::Command, "exit", "end sph with an exit status (same as quit)",
          "exit [STATUS]",    kHelp,  run};
}

}  // namespace sph::commands
