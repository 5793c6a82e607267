#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sph {

using Vec3 = Eigen::Vector3d;

// The particle store, structure of arrays: one contiguous array per field. Owned particles
// come first, ghost particles (periodic images, later halo copies) after them.
class Particles {
 public:
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<std::uint32_t> groupMask;  // bit g set: member of group g (bit 0: all)
  std::vector<Vec3> x, v, f;
  std::vector<double> mass, rho, p, e;

  size_t owned() const { return owned_; }
  size_t size() const { return id.size(); }

  // Appends an owned particle (only while there are no ghosts); returns its index.
  size_t addOwned(std::int64_t id, int type, const Vec3& position, double mass, double rho);
  void clear();

 private:
  size_t owned_ = 0;
};

}  // namespace sph
