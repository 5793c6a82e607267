// write_restart FILE
#include <fmt/format.h>

#include "app/restart_file.h"
#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/communicator.h"
#include "core/error.h"
#include "output/vtu_writer.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "FILE");
  requireBox(session, args);
  const std::string path = vtuStepFile(args[1], session.system().step);
  try {
    writeRestartFile(session, path);
  } catch (const RunError& e) {
    args.failWith(1, e.what());
  }
  session.log().message(
      fmt::format("Wrote restart file '{}' at step {} ({} particles)", path, session.system().step,
                  world().sum(static_cast<std::int64_t>(session.system().particles.owned()))));
}
}  // namespace

Entry writeRestartEntry() {
  return {
      EntryKind::Command,
      "write_restart",
      "write the complete state to a restart file",
      "write_restart FILE",
      R"help(Writes the complete state to FILE (a '*' in it becomes the step): the particles with
every field, the box, lattice, types, masses, groups and regions, the pair style and its
coefficients, the fixes with their internal state, computes, dumps and thermo settings, the
variables, step, time and time step. read_restart FILE in a new sph reads it back, and a run
from there goes on bit for bit as if it had never stopped (with the same number of threads).

The file is binary (little-endian), versioned, with a checksum; it is written under a
temporary name and renamed, so FILE is never half written. See also restart N FILE, which
writes one every N steps of a run.

LAMMPS's fileper and nfile keywords are refused with an error. LAMMPS's restart
files keep less (no fixes, computes or dumps; see read_restart) and are not read by sph.

Example:
  write_restart state.restart)help",
      run};
}

}  // namespace sph::commands
