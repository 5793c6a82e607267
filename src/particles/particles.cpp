#include "particles/particles.h"

#include <algorithm>
#include <stdexcept>

namespace sph {

namespace {
// Applies `order` to one owned field: out[k] = in[order[k]].
template <typename T>
void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = field[order[k]];
  std::copy(out.begin(), out.end(), field.begin());
}

template <typename T>
void compact(std::vector<T>& field, const std::vector<bool>& remove) {
  size_t k = 0;
  for (size_t i = 0; i < remove.size(); ++i) {
    if (!remove[i]) field[k++] = field[i];
  }
  field.resize(k);
}

// Calls f(field) for every per-particle array, so no field is forgotten.
template <typename F>
void forEachField(Particles& P, F&& f) {
  f(P.id), f(P.type), f(P.groupMask), f(P.x), f(P.v), f(P.mass), f(P.rho), f(P.e), f(P.f), f(P.p),
      f(P.drho), f(P.de), f(P.soundSpeed), f(P.vHalf), f(P.rhoHalf), f(P.eHalf);
}
}  // namespace

void Particles::resizeAll(size_t n) {
  forEachField(*this, [n](auto& field) { field.resize(n); });
}

size_t Particles::addOwned(std::int64_t newId, int newType, const Vec3& position, double newMass,
                           double newRho) {
  if (ghosts() != 0) throw std::logic_error("Particles::addOwned with ghosts present");
  const size_t i = size();
  resizeAll(i + 1);
  id[i] = newId;
  type[i] = newType;
  groupMask[i] = 1u;
  x[i] = position;
  v[i] = vHalf[i] = f[i] = Vec3::Zero();
  mass[i] = newMass;
  rho[i] = rhoHalf[i] = newRho;
  p[i] = e[i] = eHalf[i] = drho[i] = de[i] = soundSpeed[i] = 0.0;
  return owned_++;
}

void Particles::removeOwned(const std::vector<bool>& remove) {
  clearGhosts();
  forEachField(*this, [&](auto& field) { compact(field, remove); });
  owned_ = id.size();
}

void Particles::permuteOwned(const std::vector<std::uint32_t>& order) {
  if (order.size() != owned_) throw std::logic_error("Particles::permuteOwned: wrong size");
  clearGhosts();
  forEachField(*this, [&](auto& field) { permute(field, order); });
}

void Particles::clearGhosts() {
  resizeAll(owned_);
  ghostSource.clear();
  ghostShift.clear();
}

void Particles::addGhost(std::uint32_t source, const Vec3& shift) {
  const size_t g = size();
  resizeAll(g + 1);
  ghostSource.push_back(source);
  ghostShift.push_back(shift);
  forEachField(*this, [&](auto& field) { field[g] = field[source]; });
  x[g] += shift;
}

void Particles::refreshGhosts() {
  for (size_t k = 0; k < ghostSource.size(); ++k) {
    const size_t g = owned_ + k, s = ghostSource[k];
    x[g] = x[s] + ghostShift[k];
    v[g] = v[s];
    rho[g] = rho[s];
    e[g] = e[s];
    p[g] = p[s];
    mass[g] = mass[s];
    type[g] = type[s];
    groupMask[g] = groupMask[s];
    soundSpeed[g] = soundSpeed[s];
  }
}

std::int64_t Particles::maxId() const {
  std::int64_t m = 0;
  for (size_t i = 0; i < owned_; ++i) m = std::max(m, id[i]);
  return m;
}

void Particles::clear() {
  *this = Particles();
}

}  // namespace sph
