// read_restart FILE
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>

#include "app/restart_file.h"
#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/parse_number.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
namespace fs = std::filesystem;

// FILE with a '*': the existing file whose '*' stands for the largest step, as in LAMMPS.
std::string newestMatch(const Args& args, const std::string& pattern) {
  const fs::path path(pattern);
  const std::string name = path.filename().string();
  const size_t star = name.find('*');
  if (star == std::string::npos) {
    args.failWith(1, "expected the '*' in the file name, not in a folder name");
  }
  const std::string prefix = name.substr(0, star), suffix = name.substr(star + 1);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code error;
  std::string best;
  std::int64_t bestStep = -1;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string candidate = entry.path().filename().string();
    if (candidate.size() <= prefix.size() + suffix.size() || !candidate.starts_with(prefix) ||
        !candidate.ends_with(suffix)) {
      continue;
    }
    const std::string digits =
        candidate.substr(prefix.size(), candidate.size() - prefix.size() - suffix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto step = parseInteger(digits);
    if (step && *step > bestStep)
      bestStep = *step, best = (path.parent_path() / candidate).string();
  }
  if (error) {
    args.failWith(1,
                  fmt::format("cannot list the folder '{}': {}", folder.string(), error.message()));
  }
  if (best.empty()) {
    args.failWith(1, fmt::format("expected a file matching '{}', found none", pattern));
  }
  return best;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "FILE");
  const std::string path =
      args[1].find('*') == std::string::npos ? args[1] : newestMatch(args, args[1]);
  const RestartSummary s = readRestartFile(session, path);
  std::string variables = fmt::format("{} variables", s.variablesRestored);
  if (!s.variablesKept.empty()) {
    variables += fmt::format(" ({} defined already kept their values: {})", s.variablesKept.size(),
                             fmt::join(s.variablesKept, " "));
  }
  session.log().message(
      fmt::format("Read restart file '{}' (sph {}): step {}, t = {:.6g} s, {} particles, {} fixes, "
                  "{} dumps, {}",
                  path, s.writtenBy, s.step, s.time, s.particles, s.fixes, s.dumps, variables));
}
}  // namespace

Entry readRestartEntry() {
  return {
      EntryKind::Command,
      "read_restart",
      "start from a restart file",
      "read_restart FILE",
      R"help(Reads a file that write_restart or restart N FILE wrote and makes its state the current
one: the box, particles, groups, regions, lattice, styles, fixes (with their internal state),
computes, dumps, thermo settings, step, time and time step. A `run` after it goes on exactly as
the run that wrote the file would have gone on (bit for bit with the same number of threads):
its setup line ends "continues the last run". Commands after read_restart may change things
as after any other command, e.g. `run 1000`, `unfix 3` or a new dump.

Like create_box and read_data, read_restart needs a scene without a box (at the start of a
script or after clear). Variables in the file are defined unless a variable of that name
exists already (a -var on the command line, say), which keeps its value. Outputs continue
their files: a fix print file is appended to, a dump's .pvd lists the earlier steps too.

A '*' in FILE picks the existing file with the largest step in its place, so
  read_restart out/state.*.restart
reads the newest of a `restart 1000 out/state.*.restart` series.

A file that is not an sph restart file, is of another format version, is truncated or fails
its checksum is refused with an error, and the state stays as it was.

LAMMPS's restart files cannot be read, nor sph's by LAMMPS. LAMMPS's files keep
the particles, box, groups and pair coefficients but not the fixes, computes and dumps, which
its scripts define again after read_restart; sph keeps them, so define them again only to
change them (a fix defined again with its ID and style replaces it, as in LAMMPS).

Example:
  read_restart state.restart
  run 5000)help",
      run};
}

}  // namespace sph::commands
