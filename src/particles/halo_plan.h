#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sph {

// One swap of a halo exchange: this rank sends copies of particles `send` (owned, or ghosts
// of earlier swaps) shifted by `shift` to rank `to`, and receives rank `from`'s into the
// ghosts recvFirst .. recvFirst + recvCount - 1. -1 for `to` or `from`: nothing goes that way
// (a non-periodic box face). Either may be this rank (a periodic direction one subdomain
// wide).
struct HaloSwap {
  int to = -1, from = -1;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  std::vector<std::uint32_t> send;
  size_t recvFirst = 0, recvCount = 0;
};

// The swaps of a decomposed run's ghosts, in the order they were made (each direction's two
// swaps send particles within the cutoff of the subdomain's faces, the ghosts of the
// directions before included, so edge and corner neighbours are reached in one pass per
// direction). Refreshing the ghosts replays them.
struct HaloPlan {
  std::vector<HaloSwap> swaps;
  bool empty() const { return swaps.empty(); }
  void clear() { swaps.clear(); }
};

}  // namespace sph
