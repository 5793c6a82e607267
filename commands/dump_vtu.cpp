// dump ID GROUP vtu N FILE [FIELDS...]
#include "output/dump_vtu.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

DumpVtuParams parseDumpVtu(const Session& session, const Args& args, size_t fileWord, bool series) {
  DumpVtuParams params;
  params.collection = series;
  const std::string& file = args.word(fileWord, "FILE");
  const std::string name = std::filesystem::path(file).filename().string();
  const auto stars = std::count(file.begin(), file.end(), '*');
  const bool endsVtu = name.size() > 4 && name.compare(name.size() - 4, 4, ".vtu") == 0;
  if (series) {
    if (!endsVtu || stars != 1 || name.find('*') == std::string::npos) {
      args.fail(fileWord,
                "FILE ending in .vtu with one * for the step in its name (e.g. out/col_*.vtu)");
    }
  } else if (!endsVtu || stars > 1 || (stars == 1 && name.find('*') == std::string::npos)) {
    args.fail(fileWord, "FILE ending in .vtu, with at most one * (the step) in its name");
  }
  params.file = file;
  for (size_t i = fileWord + 1; i < args.size(); ++i) {
    params.fields.push_back(parseDumpField(session, args, i, true));
  }
  return params;
}

namespace {
void run(Session& session, const Args& args) {
  // `dump` checked ID, GROUP and the style; N and FILE onwards are read here.
  const int every = dumpEvery(args, 4);
  DumpVtuParams params = parseDumpVtu(session, args, 5, true);
  System& system = session.system();
  system.dumps.push_back(std::make_unique<DumpVtu>(args[1], args[2], *system.groups.bit(args[2]),
                                                   every, std::move(params)));
}
}  // namespace

Entry dumpVtuEntry() {
  return {EntryKind::DumpStyle,
          "vtu",
          "VTK XML unstructured grids with a ParaView collection",
          "dump ID GROUP vtu N FILE [FIELDS...]",
          R"help(Every N steps, one VTK XML unstructured grid (.vtu) of the group's particles:
points at the positions, one vertex cell per particle, binary appended data compressed with
zlib, and the simulation time as the field-data array TimeValue. Beside the files, a
ParaView collection is rewritten after each snapshot, so ParaView can open the series while
the run goes on: BASE.pvd (DataSet timestep="t" file="...") and BASE.vtu.series (JSON).

Arguments:
  FILE    must end in .vtu and hold one * in its name, replaced by the step:
          out/col_*.vtu writes out/col_0.vtu, out/col_100.vtu, ...
          BASE is FILE without the * and the extension, a trailing _, - or . trimmed:
          out/col_*.vtu -> out/col.pvd and out/col.vtu.series; a-*.vtu -> a.pvd;
          snap.*.vtu -> snap.pvd. Missing folders are created.
  FIELDS  point-data arrays beyond the default id type mass velocity rho p, each one of
)help" + dumpFieldHelp(true) +
              R"help(.
          position, velocity and force are 3-component arrays; ids, types and image
          counts are Int64, the rest Float64.

Examples:
  dump movie all vtu 100 out/fluid_*.vtu
  compute integ all sph/integrity/atom
  dump movie all vtu 100 out/fluid_*.vtu force drho c_integ)help",
          run};
}

}  // namespace sph::commands
