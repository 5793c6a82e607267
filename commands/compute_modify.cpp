// compute_modify thermo_temp dynamic yes|no | dynamic/dof yes|no | extra/dof N | extra N ...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 3, -1, "thermo_temp KEYWORD VALUE ...");
  args.choice(1, {"thermo_temp"},
              "thermo_temp (the temperature that thermo's temp prints; sph's own computes take "
              "no compute_modify keywords)");
  std::optional<double> extraDof = session.system().thermo.extraDof;
  bool dynamic = false;
  for (size_t i = 2; i < args.size(); i += 2) {
    const size_t keyword = args.choice(i, {"dynamic", "dynamic/dof", "extra/dof", "extra"},
                                       "dynamic, dynamic/dof, extra/dof or extra");
    if (keyword <= 1) {
      args.choice(i + 1, {"yes", "no"}, fmt::format("yes or no after {}", args[i]));
      dynamic = true;
    } else {
      extraDof =
          args.nonNegativeReal(i + 1, fmt::format("N, a non-negative number, after {}", args[i]));
    }
  }
  session.system().thermo.extraDof = extraDof;
  if (dynamic) {
    session.log().note(
        "compute_modify: sph's temperature counts the particles of every step, as with "
        "dynamic yes; dynamic changed nothing");
  }
}
}  // namespace

Entry computeModifyEntry() {
  return {EntryKind::Command,
          "compute_modify",
          "the degrees of freedom of thermo's temperature (thermo_temp)",
          "compute_modify thermo_temp dynamic yes|no | extra/dof N ...",
          R"help(Changes the temperature that thermo's keyword temp prints, which LAMMPS computes
with the compute thermo_temp: T = 2 KE / (dof k_B), with dof = dimension x particles - N.

Keywords:
  extra/dof N         N degrees of freedom taken off (default: the dimension, for the
                      momentum of the whole); also written extra N
  dynamic yes|no      accepted with a NOTE: sph counts the particles of every step, as
                      LAMMPS does with dynamic yes; also written dynamic/dof

sph's own computes (compute ID ...) take no compute_modify keywords.

Examples:
  compute_modify thermo_temp dynamic yes
  compute_modify thermo_temp extra/dof 0)help",
          run};
}

}  // namespace sph::commands
