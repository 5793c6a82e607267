// pair_style sph/rhosum N: LAMMPS's SPH summation density, mapped onto sph's.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void add(PairSphParams& pair, const Args& args, size_t first) {
  const std::int64_t every = args.nonNegativeInteger(
      first, "N, the steps between density summations (0: never, as LAMMPS)");
  if (every > 0) pair.lammps->summationEvery = static_cast<int>(every);
}

// h: the kernel support.
void coefficients(PairSphParams& pair, const Args& args, size_t first) {
  expectCoeffCount(args, first, 1, rhosumPart());
  pair.h = 0.5 * lammpsSupport(pair, args, first);
}
}  // namespace

const LammpsPairPart& rhosumPart() {
  static const LammpsPairPart part{"sph/rhosum", "N", "h", add, coefficients};
  return part;
}

Entry pairSphRhosumEntry() {
  return lammpsPartEntry<rhosumPart>(
      "LAMMPS's SPH summation density (quadric kernel)",
      "pair_style sph/rhosum N, then pair_coeff I J h",
      R"help(LAMMPS's pair style sph/rhosum (its SPH package): every N steps, before the
forces, each particle's density becomes the kernel sum
  rho_a = sum_b m_b W_ab   (b = a included)
as sph's fix sph/density/summation every N over all particles, but with LAMMPS's kernel for
it: not Lucy's but the quadric W = sigma/h^d (1 - r^2/h^2)^4 of support h (sigma = 5/pi in
2D, 2.1541870227 in 3D). N = 0 never sums (LAMMPS's default). It gives no forces: LAMMPS
scripts combine it with sph/idealgas or sph/taitwater in pair_style hybrid/overlay.

pair_coeff I J h
  h   LAMMPS's h: the kernel's support in m, twice sph's H (the same for every style)

Example (LAMMPS's examples/PACKAGES/sph/shock_tube):
  pair_style hybrid/overlay sph/rhosum 1 sph/idealgas
  pair_coeff * * sph/rhosum 4.0
  pair_coeff * * sph/idealgas 0.75 4.0)help");
}

}  // namespace sph::commands
