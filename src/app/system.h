#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "particles/groups.h"
#include "particles/particles.h"
#include "sph/pair_sph_params.h"

namespace sph {

// The engine state a script builds up: what `clear` throws away. Variables are not part of
// it (as in LAMMPS, `clear` keeps them).
struct System {
  std::string units = "si";
  int dimension = 3;
  Particles particles;
  Groups groups;
  std::optional<PairSphParams> pair;
  std::int64_t step = 0;
  double time = 0.0;
  double dt = 1e-8;  // LAMMPS's default for units si; scenes set their own
};

}  // namespace sph
