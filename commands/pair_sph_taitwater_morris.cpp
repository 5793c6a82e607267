// pair_style sph/taitwater/morris: LAMMPS's SPH Tait water with Morris's laminar viscosity,
// mapped onto pair_style sph.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void add(PairSphParams& pair, const Args&, size_t) {
  addLammpsFluid(pair, EosParams{});  // Tait, gamma 7: B and rho0 from pair_coeff
  pair.laminarVisc = LaminarViscosity{0.0, true};
}

// rho0 c0 mu h. LAMMPS's B = c0^2 rho0/7; mu is the dynamic viscosity.
void coefficients(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes&) {
  expectCoeffCount(args, first, 4, taitWaterMorrisPart());
  const double mu = args.positiveReal(first + 2, "viscosity, the dynamic viscosity in Pa s (> 0)");
  const double support = lammpsSupport(pair, args, first + 3);
  taitCoefficients(pair, args, first);
  requireSameCoefficient(args, first + 2, "dynamic viscosity", pair.laminarVisc->nu, mu);
  pair.laminarVisc->nu = mu;
  pair.h = 0.5 * support;
}
}  // namespace

const LammpsPairPart& taitWaterMorrisPart() {
  static const LammpsPairPart part{"sph/taitwater/morris", "", "rho0 c0 viscosity h", add,
                                   coefficients};
  return part;
}

Entry pairSphTaitWaterMorrisEntry() {
  return lammpsPartEntry<taitWaterMorrisPart>(
      "LAMMPS's SPH Tait water with laminar viscosity (Lucy kernel)",
      "pair_style sph/taitwater/morris, then pair_coeff I J rho0 c0 viscosity h",
      R"help(LAMMPS's pair style sph/taitwater/morris (its SPH package) as sph's own pair
loop, with LAMMPS's equations:
  P = B ((rho/rho0)^7 - 1),  B = c0^2 rho0/7   (as fix sph/pressure Tait over all particles)
  dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab
            + sum_b m_b 2 mu/(rho_a rho_b) F_ab v_ab,    grad_a W_ab = F_ab x_ab
  drho_a/dt = sum_b m_b v_ab . grad_a W_ab
  de_a/dt = 1/2 sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) v_ab . grad_a W_ab
            - sum_b m_b mu/(rho_a rho_b) F_ab |v_ab|^2
with Lucy's kernel of support h and mu the dynamic viscosity. sph's own laminarVisc NU
(Morris et al. 1997) uses NU (rho_a + rho_b) and r^2/(r^2 + 0.01 H^2) instead: the same for
rho_a = rho_b = mu/NU at r >> H. As fix sph/pressure Tait, a density outside [0.5, 2] rho0
stops the run, where LAMMPS goes on.

pair_coeff I J rho0 c0 viscosity h
  rho0       the reference density in kg/m^3
  c0         the sound speed in m/s
  viscosity  the dynamic viscosity mu in Pa s
  h          LAMMPS's h: the kernel's support in m, twice sph's H
sph keeps one value of each for all pairs of types.

Example (LAMMPS's examples/PACKAGES/sph/cavity_flow):
  pair_style hybrid sph/taitwater/morris
  pair_coeff * * sph/taitwater/morris 1000 0.1 1.0e-3 6.5e-5
  pair_coeff 2 3 none)help");
}

}  // namespace sph::commands
