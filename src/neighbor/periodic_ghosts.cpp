#include "neighbor/periodic_ghosts.h"

#include <cmath>

namespace sph {

void wrapPeriodic(Particles& particles, const Box& box, int dimension) {
  const Vec3 length = box.length();
  for (size_t i = 0; i < particles.owned(); ++i) {
    for (int d = 0; d < dimension; ++d) {
      if (!box.periodic(d)) continue;
      double& x = particles.x[i][d];
      if (x < box.lo[d] || x >= box.hi[d]) {
        double images = std::floor((x - box.lo[d]) / length[d]);
        x -= images * length[d];
        if (x >= box.hi[d]) x = box.lo[d], images += 1.0;  // rounding at the upper face
        particles.image[static_cast<size_t>(d)][i] += static_cast<std::int32_t>(images);
      }
    }
  }
}

void createPeriodicGhosts(Particles& particles, const Box& box, int dimension, double cutoff) {
  particles.clearGhosts();
  const Vec3 length = box.length();
  for (int d = 0; d < dimension; ++d) {
    if (!box.periodic(d)) continue;
    const size_t n = particles.size();  // owned and the ghosts of earlier directions
    for (size_t i = 0; i < n; ++i) {
      const bool ghost = i >= particles.owned();
      const std::uint32_t source =
          ghost ? particles.ghostSource[i - particles.owned()] : static_cast<std::uint32_t>(i);
      const Vec3 base = ghost ? particles.ghostShift[i - particles.owned()] : Vec3::Zero();
      const double x = particles.x[i][d];
      // Every image within the cutoff of the box: one on one side unless the cutoff exceeds
      // half the box (LAMMPS allows that: a particle then meets several images of another).
      // Written as lo + cutoff - (k - 1) L so that k = 1 is exactly x < lo + cutoff.
      for (int k = 1; x < box.lo[d] + cutoff - (k - 1) * length[d]; ++k) {
        Vec3 shift = base;
        shift[d] += k * length[d];
        particles.addGhost(source, shift);
      }
      for (int k = 1; x >= box.hi[d] - cutoff + (k - 1) * length[d]; ++k) {
        Vec3 shift = base;
        shift[d] -= k * length[d];
        particles.addGhost(source, shift);
      }
    }
  }
}

}  // namespace sph
