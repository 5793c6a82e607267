#include "parallel/new_particles.h"

namespace sph {

void addNewParticles(Particles& P, const std::vector<Vec3>& points, int type, double mass,
                     const Decomposition& decomposition, const Box& box, const Communicator& comm) {
  P.clearGhosts();
  std::int64_t id = comm.max(P.maxId());
  if (!comm.parallel()) {
    const size_t first = P.owned();
    P.reserve(first + points.size());  // exactly: a resize may double the capacity
    P.appendOwned(points.size());
    for (size_t k = 0; k < points.size(); ++k) {
      P.setAppended(first + k, ++id, type, points[k], mass, 0.0);
    }
    return;
  }
  std::vector<bool> mine(points.size());
  size_t count = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    mine[k] = decomposition.rankOf(points[k], box) == comm.rank();
    count += mine[k];
  }
  size_t next = P.owned();
  P.reserve(next + count);
  P.appendOwned(count);
  for (size_t k = 0; k < points.size(); ++k) {
    ++id;
    if (mine[k]) P.setAppended(next++, id, type, points[k], mass, 0.0);
  }
}

}  // namespace sph
