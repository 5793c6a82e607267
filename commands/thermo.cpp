// thermo N
#include <climits>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "N");
  const char* what = "N, the steps between thermo lines (an integer >= 0)";
  const auto every = args.nonNegativeInteger(1, what);
  if (every > INT_MAX) args.fail(1, what);
  session.system().thermo.every = static_cast<int>(every);
}
}  // namespace

Entry thermoEntry() {
  return {EntryKind::Command,
          "thermo",
          "print thermo output every N steps",
          "thermo N",
          R"help(Prints a thermo line (the columns of thermo_style) on the steps of a run that
are multiples of N, and always at the first and the last step of a run.

Arguments:
  N   the steps between lines, an integer >= 0; 0 (the default) prints only the first and
      the last step

As LAMMPS's thermo (default 0 there too).

Example:
  thermo 100)help",
          run};
}

}  // namespace sph::commands
