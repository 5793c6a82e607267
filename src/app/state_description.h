#pragma once
#include <string>

#include "core/variables.h"
#include "state/system.h"

namespace sph {

// Everything a session's commands can change, as text with every number in its shortest
// exact form: the system (units, dimension, box, lattice, regions, types and masses, every
// field of every particle, groups, the pair style and pair_coeff, fixes, computes, dumps,
// thermo and neighbour settings, step, time and time step) and the variables. Two states with
// the same description are the same state; tests compare it before and after a command that
// must change nothing.
std::string describeState(const System& system, const Variables& variables);

}  // namespace sph
