// compute ID GROUP STYLE [ARGS...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/style_lookup.h"
#include "core/variables.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 3, -1, "ID GROUP STYLE [ARGS...]");
  const System& system = session.system();
  if (!isVariableName(args[1])) args.fail(1, "a compute ID of letters, digits and _");
  if (system.findCompute(args[1])) {
    args.failWith(1, fmt::format("compute ID '{}' is already in use; uncompute it first", args[1]));
  }
  if (!system.groups.bit(args[2])) args.fail(2, "an existing group (see group)");
  const Entry& style = findStyle(session, args, EntryKind::ComputeStyle, 3);
  runStyle(session, args, style, 3);
}
}  // namespace

Entry computeEntry() {
  return {EntryKind::Command,
          "compute",
          "define a quantity derived from the particles",
          "compute ID GROUP STYLE [ARGS...]",
          R"help(Defines a compute: a global number (used as c_ID in thermo_style) or one value
per particle (used as c_ID in dumps and by compute reduce), evaluated when it is used.
`help compute STYLE` explains a style; `uncompute ID` removes it.

Arguments:
  ID      a new compute ID (letters, digits and _)
  GROUP   an existing group: the particles it covers (per-particle values are 0 outside)
  STYLE   one of the compute styles listed below

As LAMMPS's compute. Styles that LAMMPS also has (reduce, ke, ke/atom, and its SPH
package's sph/rho/atom, sph/e/atom and sph/t/atom) take LAMMPS's words and give its values.

Examples:
  compute rmax all reduce max rho
  compute integ all sph/integrity/atom)help",
          run};
}

}  // namespace sph::commands
