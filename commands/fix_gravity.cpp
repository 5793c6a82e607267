// fix ID GROUP gravity MAG vector X Y Z
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_forces.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 5, 5, "MAG vector X Y Z after gravity");
  const double magnitude = args.real(4, "MAG, the acceleration in m/s^2");
  args.choice(5, {"vector"}, "vector (the only gravity style)");
  const Vec3 direction(args.real(6, "X of the direction"), args.real(7, "Y of the direction"),
                       args.real(8, "Z of the direction"));
  if (direction.norm() == 0.0) args.fail(6, "a direction X Y Z that is not zero");
  if (session.system().dimension == 2 && direction.z() != 0.0) {
    args.fail(8, "Z = 0 in a 2D scene");
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixGravity>(t.id, t.group, t.groupBit,
                                                   magnitude * direction.normalized()));
}
}  // namespace

Entry fixGravityEntry() {
  return {EntryKind::FixStyle,
          "gravity",
          "uniform body force",
          "fix ID GROUP gravity MAG vector X Y Z",
          R"help(Adds m g to the force on every particle of the group, with g of magnitude MAG
(m/s^2) along the direction (X, Y, Z), which is normalised.

LAMMPS's gravity also has the styles chute, spherical and gradient and takes v_
variables; sph has the vector style with numbers only. MAG is an acceleration in both.

Example:
  fix gravity all gravity 9.81 vector 0 -1 0)help",
          run};
}

}  // namespace sph::commands
