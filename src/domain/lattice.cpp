#include "domain/lattice.h"

#include <cmath>

namespace sph {

Vec3 Lattice::cellSize() const {
  const double a = spacing;
  if (style == LatticeStyle::Hex) return Vec3(a, a * std::sqrt(3.0), a);
  return Vec3(a, a, a);
}

// The basis in fractions of the unit cell, as LAMMPS's lattice command defines it, each
// shifted by `origin`.
std::vector<Vec3> Lattice::basis() const {
  std::vector<Vec3> points;
  switch (style) {
    case LatticeStyle::Sq:
    case LatticeStyle::Sc:
      points = {Vec3(0, 0, 0)};
      break;
    case LatticeStyle::Sq2:
    case LatticeStyle::Hex:
      points = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0)};
      break;
    case LatticeStyle::Bcc:
      points = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5)};
      break;
    case LatticeStyle::Fcc:
      points = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
      break;
  }
  for (Vec3& p : points) p += origin;
  return points;
}

double Lattice::nearestSpacing() const {
  switch (style) {
    case LatticeStyle::Sq2:
    case LatticeStyle::Fcc:
      return spacing / std::sqrt(2.0);
    case LatticeStyle::Bcc:
      return spacing * std::sqrt(3.0) / 2.0;
    default:
      return spacing;  // sq, hex, sc
  }
}

int Lattice::dimension() const {
  return style == LatticeStyle::Sq || style == LatticeStyle::Sq2 || style == LatticeStyle::Hex ? 2
                                                                                               : 3;
}

}  // namespace sph
