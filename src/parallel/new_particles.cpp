#include "parallel/new_particles.h"

namespace sph {

void addNewParticles(Particles& P, const std::vector<Vec3>& points, int type, double mass,
                     const Decomposition& decomposition, const Box& box, const Communicator& comm) {
  P.clearGhosts();
  std::int64_t id = comm.max(P.maxId());
  // On several ranks each keeps the points in its subdomain; every point takes an id.
  std::vector<bool> mine(points.size(), true);
  size_t count = points.size();
  if (comm.parallel()) {
    count = 0;
    for (size_t k = 0; k < points.size(); ++k) {
      mine[k] = decomposition.rankOf(points[k], box) == comm.rank();
      count += mine[k];
    }
  }
  size_t next = P.owned();
  P.reserve(next + count);  // exactly: a resize may double the capacity
  P.appendOwned(count);
  for (size_t k = 0; k < points.size(); ++k) {
    ++id;
    if (mine[k]) P.setAppended(next++, id, type, points[k], mass, 0.0);
  }
}

}  // namespace sph
