// dump ID GROUP custom N FILE FIELDS...
#include "output/dump_custom.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

DumpCustomParams parseDumpCustom(const Session& session, const Args& args, size_t fileWord) {
  DumpCustomParams params;
  const std::string& file = args.word(fileWord, "FILE");
  const std::string name = std::filesystem::path(file).filename().string();
  if (name.empty() || std::count(file.begin(), file.end(), '*') > 1 ||
      (file.find('*') != std::string::npos && name.find('*') == std::string::npos)) {
    args.fail(fileWord, "FILE, with at most one * (the step) in its name");
  }
  params.file = file;
  if (fileWord + 1 >= args.size()) {
    args.fail(fileWord + 1,
              "at least one field (id type x y z vx vy vz fx fy fz rho p e mass ...)");
  }
  for (size_t i = fileWord + 1; i < args.size(); ++i) {
    params.fields.push_back(parseDumpField(session, args, i, false));
  }
  return params;
}

namespace {
void run(Session& session, const Args& args) {
  // `dump` checked ID, GROUP and the style; N and FILE onwards are read here.
  const int every = dumpEvery(args, 4);
  DumpCustomParams params = parseDumpCustom(session, args, 5);
  System& system = session.system();
  system.dumps.push_back(std::make_unique<DumpCustom>(args[1], args[2], *system.groups.bit(args[2]),
                                                      every, std::move(params)));
}
}  // namespace

Entry dumpCustomEntry() {
  return {EntryKind::DumpStyle,
          "custom",
          "LAMMPS text dump (OVITO, LAMMPS tools)",
          "dump ID GROUP custom N FILE FIELDS...",
          R"help(Every N steps, a snapshot of the group's particles in the LAMMPS text dump
format, as LAMMPS's dump custom writes it:
  ITEM: TIMESTEP / the step / ITEM: NUMBER OF ATOMS / the count /
  ITEM: BOX BOUNDS pp pp pp (ff fixed, ss shrink-wrapped) / xlo xhi / ylo yhi / zlo zhi /
  ITEM: ATOMS FIELDS... / one line per particle
OVITO, Pizza.py and the LAMMPS tools read it; ParaView does not, so scripts/dump2vtu turns
such files into .vtu files and a .pvd series (or write dump vtu directly). Integers are written as integers, real numbers
as the shortest text that reads back exactly (not LAMMPS's %g, which keeps 6 digits).

Arguments:
  FILE    with a * in its name: one file per snapshot, the * replaced by the step;
          without: every snapshot appended to FILE (emptied by the first one). Missing
          folders are created.
  FIELDS  at least one column, each one of
)help" + dumpFieldHelp(false) +
              R"help(.

Examples:
  dump text all custom 1000 out/dump.*.txt id type x y vx vy rho p
  compute prho all sph/rho/atom
  dump all_in_one all custom 100 run.lammpstrj id type x y z c_prho)help",
          run};
}

}  // namespace sph::commands
