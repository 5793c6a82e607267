#include "particles/particles.h"

#include <stdexcept>

namespace sph {

size_t Particles::addOwned(std::int64_t newId, int newType, const Vec3& position, double newMass,
                           double newRho) {
  if (size() != owned_) throw std::logic_error("Particles::addOwned with ghosts present");
  id.push_back(newId);
  type.push_back(newType);
  groupMask.push_back(1u);
  x.push_back(position);
  v.push_back(Vec3::Zero());
  f.push_back(Vec3::Zero());
  mass.push_back(newMass);
  rho.push_back(newRho);
  p.push_back(0.0);
  e.push_back(0.0);
  return owned_++;
}

void Particles::clear() {
  *this = Particles();
}

}  // namespace sph
