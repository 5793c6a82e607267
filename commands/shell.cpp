// shell CMD ...
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "app/session.h"
#include "commands/commands.h"
#include "core/error.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "a shell command");
  if (session.safeMode) args.failWith(0, "refused: sph was started with -safe");
  // `cd` must change sph's own directory; a child shell's cd would be lost.
  if (args[1] == "cd") {
    args.expectCount(2, 1, 1, "one directory after cd");
    if (chdir(args[2].c_str()) != 0) {
      args.failWith(
          2, fmt::format("cannot change directory to '{}': {}", args[2], std::strerror(errno)));
    }
    return;
  }
  std::string command;
  for (size_t i = 1; i < args.size(); ++i) command += (i > 1 ? " " : "") + args[i];
  session.log().flush();
  const int status = std::system(command.c_str());
  if (status == -1) args.failWith(1, "could not start /bin/sh");
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    session.log().warning(
        fmt::format("shell: '{}' exited with status {}", command, WEXITSTATUS(status)));
  }
}
}  // namespace

Entry shellEntry() {
  return {
      EntryKind::Command,
      "shell",
      "run a command of the operating system",
      "shell CMD ...",
      R"help(Runs CMD with /bin/sh and waits for it; a non-zero exit status is a warning. `shell cd
DIR` changes sph's own working directory. Refused when sph was started with -safe.

LAMMPS's shell runs cd, mkdir, mv, rm, rmdir and putenv itself and other commands
through the system's shell; sph runs all but cd through /bin/sh, where putenv does not exist.

Examples:
  shell mkdir -p out
  shell cd out)help",
      run};
}

}  // namespace sph::commands
