#pragma once
#include <optional>

namespace sph {

// `neighbor SKIN bin` and `neigh_modify every N delay M check yes|no`.
struct NeighborSettings {
  std::optional<double> skin;  // m; default: 0.1 × the kernel support 2h
  int every = 1;
  int delay = 0;
  bool check = true;
};

}  // namespace sph
