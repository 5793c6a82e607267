// fix ID GROUP sph/pressure Tait B RHO0 GAMMA [P0] | relativ B RHO0 [P0] | absolut B |
//                           idealgas GAMMA | lj
#include "fixes/fix_sph_pressure.h"

#include "commands/commands.h"
#include "commands/fix_support.h"

namespace sph::commands {

namespace {
EosParams parse(const Args& args) {
  EosParams eos;
  const size_t kind = args.choice(4, {"Tait", "relativ", "absolut", "idealgas", "lj"},
                                  "an equation of state (Tait, relativ, absolut, idealgas or lj)");
  eos.kind = static_cast<EosKind>(kind);
  switch (eos.kind) {
    case EosKind::Tait:
      args.expectCount(5, 3, 4, "B RHO0 GAMMA [P0] after Tait");
      eos.B = args.positiveReal(5, "B, the pressure scale in Pa (> 0)");
      eos.rho0 = args.positiveReal(6, "RHO0, the reference density in kg/m^3 (> 0)");
      eos.gamma = args.positiveReal(7, "GAMMA, the exponent (> 0, 7 for water)");
      if (args.size() == 9) eos.p0 = args.real(8, "P0, the background pressure in Pa");
      break;
    case EosKind::Relativ:
      args.expectCount(5, 2, 3, "B RHO0 [P0] after relativ");
      eos.B = args.positiveReal(5, "B, the pressure scale in Pa (> 0)");
      eos.rho0 = args.positiveReal(6, "RHO0, the reference density in kg/m^3 (> 0)");
      if (args.size() == 8) eos.p0 = args.real(7, "P0, the background pressure in Pa");
      break;
    case EosKind::Absolut:
      args.expectCount(5, 1, 1, "B after absolut");
      eos.B = args.positiveReal(5, "B, c^2 in m^2/s^2 (> 0)");
      break;
    case EosKind::IdealGas:
      args.expectCount(5, 1, 1, "GAMMA after idealgas");
      eos.gamma = args.positiveReal(5, "GAMMA, the adiabatic index (> 1)");
      if (eos.gamma <= 1.0) args.fail(5, "GAMMA, the adiabatic index (> 1)");
      break;
    case EosKind::LennardJones:
      args.expectCount(5, 0, 0, "no arguments after lj");
      break;
  }
  return eos;
}

void run(Session& session, const Args& args) {
  const EosParams eos = parse(args);
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixSphPressure>(t.id, t.group, t.groupBit, eos));
}
}  // namespace

Entry fixSphPressureEntry() {
  return {EntryKind::FixStyle,
          "sph/pressure",
          "equation of state: pressure from density",
          "fix ID GROUP sph/pressure Tait B RHO0 GAMMA [P0] | relativ B RHO0 [P0] | absolut B | "
          "idealgas GAMMA | lj",
          R"help(Sets the pressure P and sound speed c of the group's particles from their density
(and energy) once per step.

  Tait B RHO0 GAMMA [P0]   P = B ((rho/RHO0)^GAMMA - 1) + P0, c^2 = B GAMMA/RHO0 (rho/RHO0)^(GAMMA-1)
                           (weakly compressible water: GAMMA = 7, B = c0^2 RHO0/7 with c0 at
                           least 10 times the fastest flow speed)
  relativ B RHO0 [P0]      P = B (rho/RHO0 - 1) + P0, c^2 = B/RHO0
  absolut B                P = B rho, c^2 = B
  idealgas GAMMA           P = (GAMMA - 1) rho e, c^2 = GAMMA (GAMMA - 1) e; switches on the
                           energy equation de/dt with artificial-viscosity heating (set e
                           with set ... e)
  lj                       the Lennard-Jones fluid in reduced units (units lj) after Ree
                           (1980), at the temperature T = e/cv (set ... e and cv): with
                           x = rho T^(-1/4) and A(x) Ree's excess free energy per particle,
                           P = rho T (1 + x A'(x)), c^2 = T (1 + 2 x A' + x^2 A''); c = 0
                           where c^2 < 0. Switches on the energy equation; a particle with
                           T <= 0 stops the run. As LAMMPS's pair_style sph/lj computes it.

For Tait and relativ fluids a density outside [0.5, 2] RHO0 stops the run with an error
naming the step and the particle.

Examples:
  fix eos all sph/pressure Tait 2.2e5 1000 7
  fix gas all sph/pressure idealgas 1.4)help",
          run};
}

}  // namespace sph::commands
