// dump ID GROUP STYLE N FILE [FIELDS...]
#include <fmt/format.h>

#include <climits>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/style_lookup.h"
#include "core/variables.h"
#include "output/particle_fields.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 5, -1, "ID GROUP STYLE N FILE [FIELDS...]");
  const System& system = session.system();
  if (!isVariableName(args[1])) args.fail(1, "a dump ID of letters, digits and _");
  if (system.findDump(args[1])) {
    args.failWith(1, fmt::format("dump ID '{}' is already in use; undump it first", args[1]));
  }
  if (!system.groups.bit(args[2])) args.fail(2, "an existing group (see group)");
  const Entry& style = findStyle(session, args, EntryKind::DumpStyle, 3);
  dumpEvery(args, 4);
  runStyle(session, args, style, 3);
}
}  // namespace

int dumpEvery(const Args& args, size_t i) {
  const auto every = args.positiveInteger(i, "N, the steps between snapshots (a positive integer)");
  if (every > INT_MAX) args.fail(i, "N, the steps between snapshots (a positive integer)");
  return static_cast<int>(every);
}

std::string dumpFieldHelp(bool vectors) {
  return particleFieldHelp(vectors, 10) +
         ",\n          xs ys zs (positions as fractions of the box), xu yu zu (unwrapped "
         "positions,\n          x + ix L), or c_ID of a per-particle compute";
}

OutputField parseDumpField(const Session& session, const Args& args, size_t i, bool vectors) {
  const std::string& name = args[i];
  if (name.rfind("c_", 0) == 0) {
    const std::string id = name.substr(2);
    const Compute* compute = session.system().findCompute(id);
    if (!compute) args.failWith(i, fmt::format("no compute '{}' ({}); define it first", id, name));
    if (!compute->perParticle()) {
      args.failWith(
          i, fmt::format("compute '{}' ({}) gives one number, not one per particle", id, name));
    }
    return computeOutputField(id);
  }
  if (const auto coordinate = coordinateField(name)) return *coordinate;
  const ParticleFieldInfo* field = findParticleField(name);
  if (!field || (!vectors && field->components != 1)) {
    std::string names;
    for (const auto& f : particleFields()) {
      if (!vectors && f.components != 1) continue;
      if (!names.empty()) names += ' ';
      names += f.name;
    }
    args.fail(i, fmt::format("a field ({} xs ys zs xu yu zu) or c_ID", names));
  }
  return particleOutputField(*field);
}

Entry dumpEntry() {
  return {
      EntryKind::Command,
      "dump",
      "write particle snapshots every N steps",
      "dump ID GROUP STYLE N FILE [FIELDS...]",
      R"help(Writes the owned particles of GROUP to FILE on the steps of a run that are multiples
of N (the first step of a run included when it is one, as LAMMPS). `help dump STYLE`
explains a style; write_dump writes one snapshot now.

Arguments:
  ID      a new dump ID (letters, digits and _); `undump ID` removes it
  GROUP   an existing group: only its particles are written
  STYLE   vtu (VTK XML unstructured grid + ParaView .pvd/.vtu.series collection) or
          custom (the LAMMPS text dump, for OVITO and the LAMMPS tools)
  N       the steps between snapshots, a positive integer (change it with dump_modify ID
          every N)
  FILE    where to write; a * is replaced by the step number
  FIELDS  what to write per particle, depending on the style; c_ID is a per-particle compute

Examples:
  dump movie all vtu 100 out/fluid_*.vtu
  dump text fluid custom 1000 out/dump.*.txt id type x y vx vy rho p)help",
      run};
}

}  // namespace sph::commands
