// fix ID GROUP dt/sph CFL [max DTMAX]
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_timestep.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 1, 3, "CFL [max DTMAX] after dt/sph");
  const double cfl = args.positiveReal(4, "CFL, the Courant number (0 < CFL <= 1)");
  if (cfl > 1.0) args.fail(4, "CFL, the Courant number (0 < CFL <= 1)");
  std::optional<double> dtMax;
  if (args.size() > 5) {
    args.choice(5, {"max"}, "max");
    dtMax = args.positiveReal(6, "DTMAX, the largest time step in s (> 0)");
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixDtSph>(t.id, t.group, t.groupBit, cfl, dtMax));
}
}  // namespace

Entry fixDtSphEntry() {
  return {EntryKind::FixStyle,
          "dt/sph",
          "adaptive time step",
          "fix ID GROUP dt/sph CFL [max DTMAX]",
          R"help(Sets the time step before every step from the current state:
  dt = min( CFL h / max(c + |v|),  CFL sqrt(h / max|a|),  0.125 h^2/nu,  0.125 h^2/D )
with c the larger of the particle's sound speed and artVisc's CAB (Monaghan 1992), the
force condition, the viscous condition of Morris et al. (1997) when laminarVisc is on and
the conduction condition when heatConduction is on; capped at DTMAX. CFL = 0.2 to 0.3 is usual.

sph's own: LAMMPS's SPH package has no adaptive step; its fix dt/reset (also in sph)
limits the distance a particle moves per step instead.

Example:
  fix adapt all dt/sph 0.25 max 1e-4)help",
          run};
}

}  // namespace sph::commands
