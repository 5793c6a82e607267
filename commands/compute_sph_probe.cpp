// compute ID GROUP sph/probe X Y Z [FIELD] [units box|lattice]
#include "output/compute_sph_probe.h"

#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 3, 6, "X Y Z [FIELD] [units box|lattice]");
  ComputeSphProbeParams params;
  const Vec3 point(args.real(4, "a number for X"), args.real(5, "a number for Y"),
                   args.real(6, "a number for Z"));
  params.field = findParticleField("p");
  bool latticeUnits = true;
  size_t unitsWord = 0;
  bool fieldGiven = false;
  for (size_t i = 7; i < args.size(); ++i) {
    if (args[i] == "units") {
      latticeUnits = args.choice(i + 1, {"box", "lattice"}, "box or lattice after units") == 1;
      unitsWord = ++i;
      continue;
    }
    const ParticleFieldInfo* field = findParticleField(args[i]);
    if (!field || field->components != 1 || fieldGiven) {
      args.fail(i, fieldGiven ? "units box|lattice (one FIELD only)"
                              : "a one-component particle field (" + scalarParticleFieldNames() +
                                    ") or units box|lattice");
    }
    params.field = field;
    fieldGiven = true;
  }
  params.point = point.cwiseProduct(unitScale(session, args, latticeUnits, unitsWord));
  System& system = session.system();
  system.computes.push_back(
      std::make_unique<ComputeSphProbe>(args[1], args[2], *system.groups.bit(args[2]), params));
}
}  // namespace

Entry computeSphProbeEntry() {
  return {EntryKind::ComputeStyle,
          "sph/probe",
          "a particle field interpolated at a point: a pressure gauge",
          "compute ID GROUP sph/probe X Y Z [FIELD] [units box|lattice]",
          R"help(One number: FIELD (p by default) at the point (X, Y, Z), interpolated from the
particles of GROUP with the kernel and H of the current pair_style sph and normalised by
the kernel sum,
  q(x) = sum_b V_b q_b W(|x - x_b|) / sum_b V_b W(|x - x_b|),   V_b = m_b / rho_b,
so that a gauge on a wall, where the support is only partly filled, reads the fluid's value.
A point that no particle of GROUP reaches (within 2H) reads 0. Use it as c_ID in
thermo_style custom or in equal-style variables.

Arguments:
  X Y Z     the point; lattice units by default, as region; metres with units box
  FIELD     a one-component particle field: p (default), rho, vx, vy, vz, e, ...
  units     box or lattice

sph's own: LAMMPS's SPH package has no interpolating probe.

Examples:
  compute gauge fluid sph/probe 0.3219 0.012 0 units box
  compute speed fluid sph/probe 10 20 0 vx
  thermo_style custom step time c_gauge)help",
          run};
}

}  // namespace sph::commands
