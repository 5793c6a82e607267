// fix ID GROUP enforce2d
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_forces.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 0, 0, "no arguments after enforce2d");
  if (session.system().dimension != 2) args.failWith(3, "needs dimension 2");
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixEnforce2d>(t.id, t.group, t.groupBit));
}
}  // namespace

Entry fixEnforce2dEntry() {
  return {EntryKind::FixStyle,
          "enforce2d",
          "keep a 2D scene in the x-y plane",
          "fix ID GROUP enforce2d",
          R"help(Zeroes the z components of force and velocity every step. sph's 2D scenes have no
z forces anyway; the fix is accepted so that LAMMPS scripts run unchanged.

Example:
  fix 2d all enforce2d)help",
          run};
}

}  // namespace sph::commands
