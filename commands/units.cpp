// units si
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "si");
  args.choice(1, {"si"}, "si (the only unit system sph supports)");
  session.system().units = "si";
}
}  // namespace

Entry unitsEntry() {
  return {EntryKind::Command,
          "units",
          "the unit system (si)",
          "units si",
          R"help(Sets the unit system. sph works in SI units only: metres, kilograms, seconds,
kg/m^3, pascals, J/kg. `units si` is the default, so the command only documents the script;
any other LAMMPS unit system (lj, real, metal, cgs, ...) is an error.

Example:
  units si)help",
          run};
}

}  // namespace sph::commands
