// fix ID GROUP dt/reset N TMIN|NULL TMAX|NULL XMAX [units box|lattice] [emax EMAX]
#include "commands/commands.h"
#include "commands/fix_support.h"
#include "fixes/fix_timestep.h"

namespace sph::commands {

namespace {
// A bound of the time step: a positive number or NULL (none).
std::optional<double> bound(const Args& args, size_t i, const char* what) {
  if (args.word(i, what) == "NULL") return std::nullopt;
  return args.positiveReal(i, what);
}

void run(Session& session, const Args& args) {
  args.expectCount(4, 4, 8, "N TMIN TMAX XMAX [units box|lattice] [emax EMAX] after dt/reset");
  FixDtReset::Params p;
  const std::int64_t every =
      args.positiveInteger(4, "N, the steps between resets (a positive integer)");
  if (every > INT_MAX) args.fail(4, "N, the steps between resets (a positive integer)");
  p.every = static_cast<int>(every);
  p.dtMin = bound(args, 5, "TMIN, the smallest time step in s (> 0) or NULL");
  p.dtMax = bound(args, 6, "TMAX, the largest time step in s (> 0) or NULL");
  if (p.dtMin && p.dtMax && *p.dtMin > *p.dtMax) {
    args.failWith(6, "TMAX is below TMIN");
  }
  p.distanceMax = args.positiveReal(7, "XMAX, the largest distance a particle may move in a step");
  bool lattice = true;  // LAMMPS's default
  for (size_t i = 8; i < args.size(); i += 2) {
    const size_t keyword = args.choice(i, {"units", "emax"}, "units or emax");
    if (keyword == 0) {
      lattice = args.choice(i + 1, {"box", "lattice"}, "box or lattice after units") == 1;
    } else {
      p.energyMax = args.positiveReal(i + 1, "EMAX after emax, an energy in J (> 0)");
    }
  }
  if (lattice) {
    const auto& latticeDef = session.system().lattice;
    if (!latticeDef) {
      args.failWith(0,
                    "XMAX is in lattice units (the default) but there is no lattice; give "
                    "units box or define a lattice");
    }
    p.distanceMax *= latticeDef->spacing;  // LAMMPS's xlattice
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixDtReset>(t.id, t.group, t.groupBit, p));
}
}  // namespace

Entry fixDtResetEntry() {
  return {EntryKind::FixStyle,
          "dt/reset",
          "LAMMPS's time step from the largest move",
          "fix ID GROUP dt/reset N TMIN TMAX XMAX [units box|lattice] [emax EMAX]",
          R"help(LAMMPS's fix dt/reset: every N steps, and at the start of a run, sets the time
step to the largest in which no particle of GROUP moves more than XMAX,
  dt = min over particles of min(XMAX/|v|, sqrt(2 XMAX/|a|)), shortened until
       |v dt + a dt^2/2| <= XMAX,
and, with emax, in which none changes its kinetic energy by more than EMAX (|f| |v| dt).
TMIN and TMAX bound it (NULL: no bound). XMAX is in lattice spacings unless units box (as
LAMMPS). f_ID is the last step at which the time step changed. sph's own adaptive step is
fix dt/sph, from the stability conditions.

Example (LAMMPS's examples/PACKAGES/sph/water_collapse):
  fix dtfix all dt/reset 1 NULL 0.0003 0.0005 units box)help",
          run};
}

}  // namespace sph::commands
