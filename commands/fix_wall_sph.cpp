// fix ID GROUP wall/sph xplane|yplane|zplane LO|NULL HI|NULL R0 D
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_walls.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 5, 5, "xplane|yplane|zplane LO|NULL HI|NULL R0 D after wall/sph");
  const int axis =
      static_cast<int>(args.choice(4, {"xplane", "yplane", "zplane"}, "xplane, yplane or zplane"));
  if (axis >= session.system().dimension) args.fail(4, "xplane or yplane in a 2D scene");
  const auto plane = [&](size_t i, const char* what) -> std::optional<double> {
    if (args[i] == "NULL") return std::nullopt;
    return args.real(i, what);
  };
  const auto lo = plane(5, "LO, the lower wall position in m, or NULL");
  const auto hi = plane(6, "HI, the upper wall position in m, or NULL");
  if (!lo && !hi) args.fail(6, "at least one of LO and HI that is not NULL");
  if (lo && hi && *hi <= *lo) args.fail(6, "HI above LO");
  WallRepulsion wall{args.positiveReal(7, "R0, the range of the wall in m (> 0)"),
                     args.positiveReal(8, "D, the strength in m^2/s^2 (> 0)")};
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixWallSph>(t.id, t.group, t.groupBit, axis, lo, hi, wall));
}
}  // namespace

Entry fixWallSphEntry() {
  return {EntryKind::FixStyle,
          "wall/sph",
          "repulsive plane walls",
          "fix ID GROUP wall/sph xplane|yplane|zplane LO|NULL HI|NULL R0 D",
          R"help(Plane walls perpendicular to x, y or z at LO and/or HI (metres; NULL for none)
that push particles closer than R0 away with the Monaghan-type repulsion (exponents 4 and 2)
  a = D ((R0/r)^4 - (R0/r)^2) / r     for r < R0 (r at least 0.05 R0)
per unit mass along the wall normal; D is in m^2/s^2 (about 5 g H for a water column of
height H, or c0^2). As LIGGGHTS's fix wall/sph, the nearer plane pushes a particle away on
the particle's own side of it: a plane inside the fluid holds back the fluid on both sides
(a dam that unfix removes), and a particle that has passed a plane is pushed on, away from it
(keep the time step short enough that none does: fix check/timestep/sph). LIGGGHTS's D is
a force instead, D ((R0/r)^4 - (R0/r)^2) in N: a LIGGGHTS script's walls act here with
Monaghan's law.

Example:
  fix floor all wall/sph yplane 0 NULL 0.002 50)help",
          run};
}

}  // namespace sph::commands
