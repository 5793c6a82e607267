#include "run/pair_style_fixes.h"

#include "fixes/fix_sph_density.h"
#include "fixes/fix_sph_pressure.h"

namespace sph {

std::vector<std::unique_ptr<Fix>> pairStyleFixes(const PairSphParams& pair) {
  std::vector<std::unique_ptr<Fix>> fixes;
  if (!pair.lammps) return fixes;
  const LammpsPairExtras& x = *pair.lammps;
  // Group all is bit 0 (Groups).
  constexpr std::uint32_t kAll = 1u;
  // Summation first: the pressure is computed from the density it gives.
  if (x.summationEvery) {
    fixes.push_back(std::make_unique<FixSphDensityKernelSum>(
        "pair_style", "all", kAll, FixSphDensityKernelSum::Kind::LammpsQuadric, *x.summationEvery,
        x.summationPairs.types()));
  }
  if (x.continuity)
    fixes.push_back(std::make_unique<FixSphDensityContinuity>("pair_style", "all", kAll));
  if (x.eos) fixes.push_back(std::make_unique<FixSphPressure>("pair_style", "all", kAll, *x.eos));
  return fixes;
}

}  // namespace sph
