// pair_style sph/taitwater: LAMMPS's SPH Tait water, mapped onto pair_style sph.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void add(PairSphParams& pair, const Args&, size_t) {
  addLammpsFluid(pair, EosParams{});  // Tait, gamma 7: B and rho0 from pair_coeff
  pair.artVisc = ArtificialViscosity{};
}

// rho0 c0 alpha h. LAMMPS's B = c0^2 rho0/7 and Pi = -alpha (c0_a + c0_b) mu/(rho_a + rho_b)
// with mu = h v.r/(r^2 + 0.01 h^2): sph's artVisc with CAB = c0, alpha 2 alpha_LAMMPS (its mu
// has H = h/2) and eta^2 0.01 h^2.
void coefficients(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes&) {
  expectCoeffCount(args, first, 4, taitWaterPart());
  taitCoefficients(pair, args, first);
  const double c0 = args.positiveReal(first + 1, "c0, the sound speed in m/s (> 0)");
  const double alpha =
      args.nonNegativeReal(first + 2, "alpha, LAMMPS's artificial viscosity (>= 0)");
  const double support = lammpsSupport(pair, args, first + 3);
  requireSameCoefficient(args, first + 2, "artificial viscosity", pair.artVisc->alpha, 2.0 * alpha,
                         0.5 * pair.artVisc->alpha, alpha);
  pair.artVisc->soundSpeed = c0;
  pair.artVisc->alpha = 2.0 * alpha;
  pair.artVisc->eta2 = 0.01 * support * support;
  pair.h = 0.5 * support;
}
}  // namespace

const LammpsPairPart& taitWaterPart() {
  static const LammpsPairPart part{"sph/taitwater", "", "rho0 c0 alpha h", add, coefficients};
  return part;
}

Entry pairSphTaitWaterEntry() {
  return lammpsPartEntry<taitWaterPart>(
      "LAMMPS's SPH Tait water (Lucy kernel)",
      "pair_style sph/taitwater, then pair_coeff I J rho0 c0 alpha h",
      R"help(LAMMPS's pair style sph/taitwater (its SPH package) as sph's own pair loop, with
LAMMPS's equations:
  P = B ((rho/rho0)^7 - 1),  B = c0^2 rho0/7   (as fix sph/pressure Tait over all particles)
  dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad_a W_ab
  Pi_ab = -alpha (c0 + c0) mu_ab/(rho_a + rho_b) for approaching pairs,
          mu_ab = h v_ab.x_ab/(r^2 + 0.01 h^2)
  drho_a/dt = sum_b m_b v_ab . grad_a W_ab
  de_a/dt = 1/2 sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) v_ab . grad_a W_ab
with Lucy's kernel of support h. In sph's words: artVisc 2*alpha 0 c0 0.01h^2 (sph's mu
has H = h/2), the energy equation in its averaged form. As fix sph/pressure Tait, a density
outside [0.5, 2] rho0 stops the run, where LAMMPS goes on. Integrate with fix sph (LAMMPS's)
or nve/sph.

pair_coeff I J rho0 c0 alpha h
  rho0   the reference density in kg/m^3
  c0     the sound speed in m/s
  alpha  LAMMPS's artificial viscosity (>= 0)
  h      LAMMPS's h: the kernel's support in m, twice sph's H
sph keeps one value of each for all pairs of types.

Example:
  pair_style sph/taitwater
  pair_coeff * * 1000.0 10.0 1.0 0.03)help");
}

}  // namespace sph::commands
