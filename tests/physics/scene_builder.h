#pragma once
// Builds small scenes directly in a System (no scene commands), for physics tests.
#include <random>

#include "state/system.h"

namespace sph::test {

// A box from lo to hi with the given boundaries, one particle type that interacts with
// itself, the group "all" only.
inline void makeBox(System& s, int dimension, const Vec3& lo, const Vec3& hi,
                    BoundaryKind boundary) {
  s.dimension = dimension;
  s.box.defined = true;
  s.box.lo = lo;
  s.box.hi = hi;
  s.box.boundary = {boundary, boundary, dimension == 2 ? BoundaryKind::Periodic : boundary};
  s.ntypes = 2;
  s.typeMass.assign(3, 0.0);
  s.interacts.assign(9, true);
}

// Particles on a square (2D) or cubic (3D) lattice of spacing dx filling [lo, hi), cell
// centred, with mass rho0 dx^d and density rho0; returns the number added.
inline size_t fillLattice(System& s, const Vec3& lo, const Vec3& hi, double dx, double rho0,
                          int type = 1) {
  const int d = s.dimension;
  const int nx = static_cast<int>(std::lround((hi.x() - lo.x()) / dx));
  const int ny = static_cast<int>(std::lround((hi.y() - lo.y()) / dx));
  const int nz = d == 3 ? static_cast<int>(std::lround((hi.z() - lo.z()) / dx)) : 1;
  const double mass = rho0 * std::pow(dx, d);
  size_t added = 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const Vec3 x(lo.x() + (i + 0.5) * dx, lo.y() + (j + 0.5) * dx,
                     d == 3 ? lo.z() + (k + 0.5) * dx : 0.0);
        s.particles.addOwned(s.particles.maxId() + 1, type, x, mass, rho0);
        ++added;
      }
    }
  }
  return added;
}

// Random velocities of amplitude `amplitude` (seeded, so tests are repeatable).
inline void randomVelocities(System& s, double amplitude, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    s.particles.v[i] = Vec3(u(random), u(random), s.dimension == 3 ? u(random) : 0.0);
  }
}

inline Vec3 totalMomentum(const System& s) {
  Vec3 p = Vec3::Zero();
  for (size_t i = 0; i < s.particles.owned(); ++i) p += s.particles.mass[i] * s.particles.v[i];
  return p;
}

}  // namespace sph::test
