#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace sph {

// What the last run kept besides the particle store, array group by array group, at its end
// (`info memory`): its rollback copy, neighbour structures and pair arrays die with the run,
// so the run records them here.
struct RunMemory {
  struct Part {
    std::string name;
    size_t bytes = 0;
  };
  std::vector<Part> parts;
  size_t particles = 0;  // owned particles at the end of the run
};

}  // namespace sph
