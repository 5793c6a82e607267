// fix ID GROUP check/timestep/sph N FRACTION
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_timestep.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 2, 2, "N FRACTION after check/timestep/sph");
  const int every = static_cast<int>(args.positiveInteger(4, "N, a positive number of steps"));
  const double fraction = args.positiveReal(5, "FRACTION of the stability limit (0 < F <= 1)");
  if (fraction > 1.0) args.fail(5, "FRACTION of the stability limit (0 < F <= 1)");
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixCheckTimestepSph>(t.id, t.group, t.groupBit, every, fraction));
}
}  // namespace

Entry fixCheckTimestepSphEntry() {
  return {EntryKind::FixStyle,
          "check/timestep/sph",
          "guard the time step",
          "fix ID GROUP check/timestep/sph N FRACTION",
          R"help(Every N steps compares the time step with the stability limit of the current
state, min(h / max(c + |v|), sqrt(h / max|a|), 0.125 h^2/nu) (the conditions of dt/sph with
CFL = 1). Above FRACTION of the limit it warns once, naming the particle and the condition;
above the limit itself it stops the run with an error.

sph's own: LAMMPS has no guard of the SPH time step (its fix dt/reset, also in sph,
limits the distance moved per step).

Example:
  fix guard all check/timestep/sph 100 0.5)help",
          run};
}

}  // namespace sph::commands
