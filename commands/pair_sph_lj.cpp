// pair_style sph/lj: LAMMPS's SPH Lennard-Jones fluid, mapped onto pair_style sph.
#include <cmath>

#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void add(PairSphParams& pair, const Args&, size_t) {
  EosParams eos;
  eos.kind = EosKind::LennardJones;
  addLammpsFluid(pair, eos);
  ArtificialViscosity viscosity;
  viscosity.localSoundSpeed = true;
  pair.artVisc = viscosity;
}

// LAMMPS's correction for the Lennard-Jones interaction beyond the cutoff, taken to be the
// kernel support h (reduced units): -11.1701 (h^-9 - 1.5 h^-3), added to each particle's P/rho^2.
double longRangeCorrection(double support) {
  const double inverse3 = 1.0 / (support * support * support);
  return -11.1701 * (inverse3 * inverse3 * inverse3 - 1.5 * inverse3);
}

// viscosity h: LAMMPS's alpha and kernel support. LAMMPS's Pi = -alpha (c_a + c_b) mu/(rho_a +
// rho_b) with mu = h v.r/(r^2 + 0.01 h^2); sph's mu has H = h/2, so its alpha is 2 alpha_LAMMPS.
void coefficients(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes&) {
  expectCoeffCount(args, first, 2, ljPart());
  const double support = localViscosityCoefficients(pair, args, first, 1.0);
  pair.lammps->pressureOffset = longRangeCorrection(support);
}
}  // namespace

const LammpsPairPart& ljPart() {
  static const LammpsPairPart part{"sph/lj", "", "viscosity h", add, coefficients};
  return part;
}

Entry pairSphLjEntry() {
  return lammpsPartEntry<ljPart>(
      "LAMMPS's SPH Lennard-Jones fluid (Lucy kernel, reduced units)",
      "pair_style sph/lj, then pair_coeff I J viscosity h",
      R"help(LAMMPS's pair style sph/lj (its SPH package) as sph's own pair loop: a fluid of
Lennard-Jones particles in reduced units (epsilon = sigma = m = k_B = 1; use units lj), with
LAMMPS's equations:
  T = e/cv              (set ... sph/e and sph/cv, or read_data's ESPH and CV columns)
  P, c                  Ree's (1980) equation of state of the Lennard-Jones fluid, as fix
                        sph/pressure would compute it: P = rho T (1 + x A'(x)),
                        c^2 = T (1 + 2 x A' + x^2 A''), x = rho T^(-1/4)
  dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + 2 L + Pi_ab) grad_a W_ab
  L = -11.1701 (h^-9 - 1.5 h^-3), the long-range correction for a cutoff at h
  Pi_ab = -alpha (c_a + c_b) mu_ab/(rho_a + rho_b) for approaching pairs,
          mu_ab = h v_ab.x_ab/(r^2 + 0.01 h^2)
  drho_a/dt = sum_b m_b v_ab . grad_a W_ab
  de_a/dt = 1/2 sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + 2 L + Pi_ab) v_ab . grad_a W_ab
with Lucy's kernel of support h. In sph's words: artVisc with alpha_sph = 2 alpha and eta^2 =
0.01 h^2 on the mean of the particles' sound speeds, the energy equation in its averaged form,
and L added to every particle's P/rho^2. Every particle needs T = e/cv > 0: the run stops
with an ERROR naming the first that has not. Integrate with fix sph (LAMMPS's) or nve/sph.

Differs from LAMMPS (2022) in one point: LAMMPS's loop adds L to particle a's P_a/rho_a^2
once more for each of a's neighbours in turn (the k-th neighbour sees k L), so that its forces
depend on the order of its neighbour list. sph adds L once per particle and pair, as the
equation above. The two agree where L = 0, at h = 1.5^(-1/6) = 0.9347.

pair_coeff I J viscosity h
  viscosity  LAMMPS's alpha (>= 0)
  h          LAMMPS's h: the kernel's support (reduced units), twice sph's H
sph keeps one alpha and one h for all pairs of types.

Example:
  units lj
  pair_style sph/lj
  pair_coeff * * 1.0 2.5
  set group all sph/e 2.0 sph/cv 1.0)help");
}

}  // namespace sph::commands
