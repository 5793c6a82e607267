// fix ID GROUP addforce FX FY FZ
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_forces.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 3, 3, "FX FY FZ after addforce");
  const auto components = forceComponents(session, args, false);
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixSetAddForce>(t.id, t.group, t.groupBit, false, components));
}
}  // namespace

Entry fixAddforceEntry() {
  return {EntryKind::FixStyle,
          "addforce",
          "add a constant force",
          "fix ID GROUP addforce FX FY FZ",
          R"help(Adds the force (FX, FY, FZ) in N to each particle of the group every step (for
a force per unit mass, such as a body force driving a channel flow, use fix gravity). In a 2D
scene FZ is 0.

LAMMPS's addforce also takes v_ variables for FX FY FZ and the keywords every,
region and energy; sph takes numbers only and refuses the rest with an error.

Example:
  fix push all addforce 1e-6 0 0)help",
          run};
}

}  // namespace sph::commands
