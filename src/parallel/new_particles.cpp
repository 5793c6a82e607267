#include "parallel/new_particles.h"

namespace sph {

void addNewParticles(Particles& P, const std::vector<Vec3>& points, int type, double mass,
                     const Decomposition& decomposition, const Box& box, const Communicator& comm) {
  P.clearGhosts();
  std::int64_t id = comm.max(P.maxId());
  if (!comm.parallel()) {
    P.reserve(P.owned() + points.size());
    for (const Vec3& x : points) P.addOwned(++id, type, x, mass, 0.0);
    return;
  }
  std::vector<bool> mine(points.size());
  size_t count = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    mine[k] = decomposition.rankOf(points[k], box) == comm.rank();
    count += mine[k];
  }
  P.reserve(P.owned() + count);
  for (size_t k = 0; k < points.size(); ++k) {
    ++id;
    if (mine[k]) P.addOwned(id, type, points[k], mass, 0.0);
  }
}

}  // namespace sph
