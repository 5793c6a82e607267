#pragma once
// The fixes that stand for what a LAMMPS SPH pair style computes in its own pair loop
// (PairSphParams::lammps): its equation of state, its dρ/dt and its summation density, each
// the fix that sph has for it, over all particles. A run applies them before the script's own.
#include <memory>
#include <vector>

#include "sph/pair_sph_params.h"
#include "state/fix.h"

namespace sph {

std::vector<std::unique_ptr<Fix>> pairStyleFixes(const PairSphParams& pair);

}  // namespace sph
