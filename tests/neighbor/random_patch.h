#pragma once
// A jittered lattice patch of particles for the pair-loop tests.
#include <cstdint>
#include <random>

#include "particles/particles.h"

namespace sph::test {

// perSide² (2D) or perSide³ (3D) particles on a lattice of spacing dx, each moved by up to
// 0.3 dx, with random masses, densities, velocities, pressures (some negative) and sound speeds.
inline Particles randomPatch(int dimension, int perSide, double dx, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx), unit(-1.0, 1.0);
  Particles P;
  const int nz = dimension == 3 ? perSide : 1;
  const double volume = dimension == 3 ? dx * dx * dx : dx * dx;  // m = rho V, about
  std::int64_t id = 1;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < perSide; ++j) {
      for (int i = 0; i < perSide; ++i) {
        Vec3 x(i * dx + jitter(random), j * dx + jitter(random),
               dimension == 3 ? k * dx + jitter(random) : 0.0);
        const size_t a = P.addOwned(id++, 1, x, volume * 1000.0 * (1.0 + 0.1 * unit(random)),
                                    1000.0 * (1.0 + 0.01 * unit(random)));
        P.v[a] = Vec3(unit(random), unit(random), dimension == 3 ? unit(random) : 0.0);
        P.p[a] = 500.0 * unit(random);
        P.soundSpeed[a] = 20.0 + unit(random);
      }
    }
  }
  return P;
}

}  // namespace sph::test
