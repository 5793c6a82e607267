#pragma once
#include <vector>

#include "particles/particles.h"

namespace sph {

// 2D: sq, sq2, hex (in the x-y plane); 3D: sc, bcc, fcc.
enum class LatticeStyle { Sq, Sq2, Hex, Sc, Bcc, Fcc };

// A lattice as in LAMMPS's `lattice` command, with SPACING the lattice constant in metres.
struct Lattice {
  LatticeStyle style = LatticeStyle::Sq;
  double spacing = 0.0;        // the lattice constant a (m)
  Vec3 origin = Vec3::Zero();  // fractional offset of the basis within the unit cell, [0,1)

  // Edge lengths of the unit cell (m): lattice units → metres per axis (LAMMPS's xlattice
  // ylattice zlattice). hex has a cell of a × a√3.
  Vec3 cellSize() const;
  // Basis points in fractions of the unit cell.
  std::vector<Vec3> basis() const;
  // The nearest-neighbour distance Δp (m): a for sq, sc and hex, a/√2 for sq2 and fcc, a√3/2
  // for bcc. tensCorr's default DELTAP.
  double nearestSpacing() const;
  int dimension() const;  // 2 for sq, sq2, hex; 3 otherwise
};

}  // namespace sph
