// units si | lj
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "si or lj");
  const size_t style =
      args.choice(1, {"si", "lj"}, "si or lj (LAMMPS's other unit systems are not sph's)");
  System& s = session.system();
  const std::string units = style == 0 ? "si" : "lj";
  // LAMMPS's defaults that follow the units, set when they change: the time step, and
  // thermo's normalisation.
  if (units != s.units) {
    s.units = units;
    s.dt = style == 0 ? 1e-8 : 0.005;
    s.thermo.normalize = style == 1;
  }
  if (style == 1) {
    session.log().note(
        "units lj: sph computes with the script's numbers as they are (they must be consistent, "
        "as in LAMMPS's SPH examples); temp takes k_B = 1, the time step is 0.005 and thermo "
        "normalises by the particle count until timestep and thermo_modify norm say otherwise");
  }
}
}  // namespace

Entry unitsEntry() {
  return {EntryKind::Command,
          "units",
          "the unit system (si, or LAMMPS's lj)",
          "units si|lj",
          R"help(Sets the unit system. sph works in SI units: metres, kilograms, seconds,
kg/m^3, pascals, J/kg. `units si` is the default, so the command only documents the script.
`units lj` is LAMMPS's reduced units, as LAMMPS's SPH examples use them: sph then takes the
script's numbers as they are (its equations have no constants of their own), temp uses
k_B = 1, and as in LAMMPS the time step becomes 0.005 and thermo normalises extensive
columns by the particle count (thermo_modify norm no turns it off). Changing the units resets
the time step, so give it before timestep. LAMMPS's other unit systems (real, metal, cgs,
...) are an error.

Example:
  units si)help",
          run};
}

}  // namespace sph::commands
