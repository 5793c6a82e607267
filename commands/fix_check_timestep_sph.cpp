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
          R"help(Before the first step and every N steps compares the time step with the
stability limit, the smaller of
  the integrator's limit at rest   0.4 H / c0
  the present state's conditions   min(H / max(c + |v|), sqrt(H / max|a|), 0.125 H^2/nu)
with H the pair style's smoothing length, c0 the largest sound speed at the reference
density of the scene's equations of state (fix sph/pressure; at least artVisc's CAB; this
limit is left out where none has one, as for an ideal gas), c the particle's sound speed
(at least CAB), and the second line the conditions of dt/sph at CFL = 1. 0.4 h/c0 is what this
integrator takes: in the dam break of share/validation/timestep a fixed step of up to 0.44
h/c0 runs to its end and 0.45 blows up, while the impact's brief rise of c + |v| (by half)
does no harm. Above FRACTION of the limit it warns once, naming the particle and the
condition; above the limit it stops the run with an error, so a step that would blow up is
refused at step 0.

  N          steps between checks, > 0
  FRACTION   0 < FRACTION <= 1, of the limit

sph's own: LAMMPS has no guard of the SPH time step (its fix dt/reset, also in sph,
limits the distance moved per step).

Example:
  fix guard all check/timestep/sph 100 0.5)help",
          run};
}

}  // namespace sph::commands
