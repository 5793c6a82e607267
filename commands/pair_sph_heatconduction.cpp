// pair_style sph/heatconduction: LAMMPS's SPH heat conduction, mapped onto pair_style sph.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void add(PairSphParams& pair, const Args&, size_t) {
  pair.heatConduction = HeatConduction{0.0, true};
}

// D h: LAMMPS's diffusion coefficient and kernel support h = 2 H.
void coefficients(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes&) {
  expectCoeffCount(args, first, 2, heatConductionPart());
  const double D = args.positiveReal(first, "D, the heat diffusion coefficient in m^2/s (> 0)");
  const double support = lammpsSupport(pair, args, first + 1);
  requireSameCoefficient(args, first, "diffusion coefficient D", pair.heatConduction->diffusivity,
                         D);
  pair.heatConduction->diffusivity = D;
  pair.h = 0.5 * support;
}
}  // namespace

const LammpsPairPart& heatConductionPart() {
  static const LammpsPairPart part{"sph/heatconduction", "", "D h", add, coefficients};
  return part;
}

Entry pairSphHeatConductionEntry() {
  return lammpsPartEntry<heatConductionPart>(
      "LAMMPS's SPH heat conduction (Lucy kernel)",
      "pair_style sph/heatconduction, then pair_coeff I J D h",
      R"help(LAMMPS's pair style sph/heatconduction (its SPH package, Ganzenmueller et al.),
as sph's own pair loop: the same as
  pair_style sph lucy H heatConduction D
with H = h/2, except that the energy that diffuses is each particle's m e, as in LAMMPS:
  m_a de_a/dt = sum_b 2 m_a m_b/(m_a + m_b) (rho_a + rho_b)/(rho_a rho_b) D
                      (m_a e_a - m_b e_b) F_ab,     grad_a W_ab = F_ab x_ab,
which is sph's heatConduction when all masses are equal. There is no pressure force (P = 0
unless a fix sph/pressure sets it). The particles keep their densities; use fix
sph/stationary (LAMMPS's integrator, which advances e only) or fix sph.

pair_coeff I J D h
  D   the diffusion coefficient in m^2/s (> 0)
  h   LAMMPS's h: the kernel's support in m, twice sph's H
sph keeps one D and one h for all pairs of types: a pair_coeff that gives other values than
the first is an ERROR.

Example (LAMMPS's examples/PACKAGES/sph/heatconduction):
  pair_style sph/heatconduction
  pair_coeff 1 1 1.0e-4 2.0e-2)help");
}

}  // namespace sph::commands
