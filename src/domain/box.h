#pragma once
#include <array>

#include "particles/particles.h"

namespace sph {

// p: periodic; f: fixed (a particle leaving is lost); s: shrink-wrapped (the box follows the
// particles in that direction, rebuilt with the neighbour list).
enum class BoundaryKind { Periodic, Fixed, Shrink };

// The simulation box: an axis-aligned block from lo to hi (metres). In 2D only x and y
// matter.
struct Box {
  bool defined = false;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::array<BoundaryKind, 3> boundary{BoundaryKind::Periodic, BoundaryKind::Periodic,
                                       BoundaryKind::Periodic};

  Vec3 length() const { return hi - lo; }
  bool periodic(int d) const { return boundary[d] == BoundaryKind::Periodic; }
  bool inside(const Vec3& x, int dimension) const {
    for (int d = 0; d < dimension; ++d) {
      if (x[d] < lo[d] || x[d] >= hi[d]) return false;
    }
    return true;
  }
};

}  // namespace sph
