// fix ID GROUP STYLE ARGS...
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
  if (!isVariableName(args[1])) args.fail(1, "a fix ID of letters, digits and _");
  if (!system.groups.bit(args[2])) args.fail(2, "an existing group (see group)");
  const Entry& style = findStyle(session, args, EntryKind::FixStyle, 3);
  if (const Fix* existing = system.findFix(args[1]); existing && existing->style() != args[3]) {
    args.failWith(1, fmt::format("fix ID '{}' is already a {} fix; unfix it first", args[1],
                                 existing->style()));
  }
  runStyle(session, args, style, 3);
}
}  // namespace

Entry fixEntry() {
  return {EntryKind::Command,
          "fix",
          "apply an integrator, force or constraint to a group",
          "fix ID GROUP STYLE ARGS...",
          R"help(Adds a fix: something done to the particles of GROUP at fixed points of every
step (integrators, equations of state, density updates, body forces, walls, time-step
control). `help fix STYLE` explains a style. Fixes act in the order they were given, except
that density updates always come before equations of state. Giving an existing ID again
replaces that fix (it must be of the same style); `unfix ID` removes it.

As LAMMPS's fix. The fixed place of density updates and equations of state is sph's own:
LAMMPS's SPH package computes both inside its pair styles, not in fixes.

Example:
  fix integrate all nve/sph
  fix eos all sph/pressure Tait 2.2e5 1000 7)help",
          run};
}

}  // namespace sph::commands
