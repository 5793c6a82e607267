#pragma once
// What communicate and comm_modify share: LAMMPS's ghost keywords, checked and then ignored.
#include "shell/args.h"

namespace sph::commands {

inline constexpr const char* kGhostNote =
    "sph's ghost particles always carry positions, velocities, densities and pressures out "
    "to the neighbour cutoff; nothing changed";

// Checks the keyword/value pairs mode, cutoff, group and vel from word `first` on.
inline void checkGhostKeywords(const Args& args, size_t first) {
  for (size_t i = first; i < args.size(); i += 2) {
    const size_t keyword =
        args.choice(i, {"mode", "cutoff", "group", "vel"}, "mode, cutoff, group or vel");
    if (keyword == 0) {
      args.choice(i + 1, {"single", "multi"}, "single or multi after mode");
    } else if (keyword == 1) {
      args.nonNegativeReal(i + 1, "R, a non-negative distance, after cutoff");
    } else if (keyword == 2) {
      args.word(i + 1, "a group ID after group");
    } else {
      args.choice(i + 1, {"yes", "no"}, "yes or no after vel");
    }
  }
}

}  // namespace sph::commands
