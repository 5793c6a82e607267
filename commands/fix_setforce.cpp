// fix ID GROUP setforce FX|NULL FY|NULL FZ|NULL
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_forces.h"

namespace sph::commands {

std::array<std::optional<double>, 3> forceComponents(const Session& session, const Args& args,
                                                     bool allowNull) {
  std::array<std::optional<double>, 3> c;
  const char* names[3] = {"FX", "FY", "FZ"};
  for (int d = 0; d < 3; ++d) {
    const size_t i = 4 + static_cast<size_t>(d);
    if (allowNull && args.word(i, "a force component") == "NULL") continue;
    c[d] = args.real(i, std::string(names[d]) + (allowNull ? " in N, or NULL" : " in N"));
  }
  // A 2D store has no z component to act on: refuse a force the run would silently drop.
  if (session.system().dimension == 2 && c[2] && *c[2] != 0.0) {
    args.fail(6, allowNull ? "FZ = 0 or NULL in a 2D scene" : "FZ = 0 in a 2D scene");
  }
  return c;
}

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 3, 3, "FX|NULL FY|NULL FZ|NULL after setforce");
  const auto components = forceComponents(session, args, true);
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixSetAddForce>(t.id, t.group, t.groupBit, true, components));
}
}  // namespace

Entry fixSetforceEntry() {
  return {EntryKind::FixStyle,
          "setforce",
          "set force components",
          "fix ID GROUP setforce FX|NULL FY|NULL FZ|NULL",
          R"help(Sets the components of the force (N) on each particle of the group after the
pair forces and earlier fixes; NULL leaves a component alone. With 0 0 0 and an integrator,
particles keep their velocity. In a 2D scene FZ is 0 or NULL.

LAMMPS's setforce also takes v_ variables and the region keyword; sph takes
numbers and NULL only and refuses the rest with an error.

Example:
  fix hold piston setforce 0 NULL 0)help",
          run};
}

}  // namespace sph::commands
