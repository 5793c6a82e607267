// mass TYPE|*|I*J VALUE
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, 2, "TYPE VALUE");
  requireBox(session, args);
  System& s = session.system();
  const IntRange types = typeRange(args, 1, s.ntypes);
  const double mass = args.positiveReal(2, "VALUE, the particle mass in kg (> 0)");
  for (std::int64_t t = types.lo; t <= types.hi; ++t) s.typeMass[static_cast<size_t>(t)] = mass;
  Particles& P = s.particles;
  for (size_t i = 0; i < P.size(); ++i) {
    if (types.contains(P.type[i])) P.mass[i] = mass;
  }
}
}  // namespace

Entry massEntry() {
  return {
      EntryKind::Command,
      "mass",
      "the mass of the particles of a type",
      "mass TYPE|*|I*J VALUE",
      R"help(Sets the mass (kg, > 0) of the particles of one type, of all types (*) or of a range
of types (2*3, *2, 2*). It applies to the particles that exist now and to those create_atoms
makes later. A mass that gives a chosen density: set type 1 mass auto RHO0.

As LAMMPS's mass (LAMMPS's SPH package sets a mass per type this way too). `mass auto`
belongs to set, not to mass.

Examples:
  mass 1 1e-6
  mass * 2.5e-7)help",
      run};
}

}  // namespace sph::commands
