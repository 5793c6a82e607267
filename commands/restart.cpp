// restart 0 | restart N FILE | restart N FILE1 FILE2
#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 3, "N [FILE [FILE2]]");
  RestartSettings settings;
  settings.every = args.nonNegativeInteger(1, "N, write a restart file every N steps (0: never)");
  if (settings.every == 0) {
    args.expectCount(2, 0, 0, "nothing after 0 (restart 0 turns restart files off)");
  } else {
    args.expectCount(2, 1, 2, "FILE or FILE1 FILE2 after N");
    for (size_t i = 2; i < args.size(); ++i) settings.files.push_back(args[i]);
    if (settings.files.size() == 2) {
      for (size_t i = 2; i < 4; ++i) {
        if (args[i].find('*') != std::string::npos) {
          args.failWith(i, "expected a file name without '*' (two files are written in turn)");
        }
      }
      if (settings.files[0] == settings.files[1]) {
        args.failWith(3, "expected a second file different from the first");
      }
    }
  }
  session.system().restart = settings;
}
}  // namespace

Entry restartEntry() {
  return {
      EntryKind::Command,
      "restart",
      "write restart files every N steps of a run",
      "restart 0 | restart N FILE | restart N FILE1 FILE2",
      R"help(During runs, writes a restart file (as write_restart) on every step that is a multiple
of N, after that step's thermo and dump output:
  restart N FILE          a '*' in FILE becomes the step, so each one is kept
                          (without '*' the one file is replaced each time)
  restart N FILE1 FILE2   FILE1 and FILE2 in turn, so one complete file survives whatever
                          happens while the other is written
  restart 0               no more restart files
Each file is written under a temporary name and renamed into place. read_restart reads one
back (with '*', the newest). The setting is part of the state that restart files keep.

In LAMMPS, FILE without '*' gets the step appended (FILE.1000, FILE.2000, ...);
sph writes FILE itself each time, so write FILE.* to keep a series. LAMMPS's fileper and
nfile keywords are refused with an error.

Example:
  restart 1000 out/state.*.restart)help",
      run};
}

}  // namespace sph::commands
