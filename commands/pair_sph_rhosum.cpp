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

// h: the kernel support. The types are those the sum is over.
void coefficients(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes& types) {
  expectCoeffCount(args, first, 1, rhosumPart());
  pair.h = 0.5 * lammpsSupport(pair, args, first);
  types.forEach([&](int i, int j) { pair.lammps->summationPairs.add(types.ntypes, i, j); });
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
forces, the density of each particle of the types its pair_coeff names becomes the kernel sum
  rho_a = sum_b m_b W_ab   (b = a included, b of those types only)
as sph's fix sph/density/summation every N, but with LAMMPS's kernel for it: not Lucy's but
the quadric W = sigma/h^d (1 - r^2/h^2)^4 of support h (sigma = 5/pi in 2D, 2.1541870227 in
3D). N = 0 never sums (LAMMPS's default). It gives no forces: LAMMPS scripts combine it with
sph/idealgas or sph/taitwater in pair_style hybrid/overlay.

pair_coeff I J h
  h   LAMMPS's h: the kernel's support in m, twice sph's H (the same for every style)
The types of the pairs named are the ones summed, as in LAMMPS, where hybrid/overlay gives
each style the pairs of its pair_coeff lines: with pair_coeff 1 1 sph/rhosum, type 1 (water)
sums over type 1 and the other types (walls) keep the density their fix integrates. The
pairs must be every pair within those types (1 1, 2 2 and 1 2; not 1 1 and 2 2 alone).

Example (LAMMPS's examples/PACKAGES/sph/shock_tube):
  pair_style hybrid/overlay sph/rhosum 1 sph/idealgas
  pair_coeff * * sph/rhosum 4.0
  pair_coeff * * sph/idealgas 0.75 4.0)help");
}

}  // namespace sph::commands
