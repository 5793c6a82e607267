#include "particles/particles.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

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
}  // namespace

void Particles::setDimension(int dimension) {
  for (VectorField* field : {&x, &v, &f, &vHalf}) {
    if (dimension == 2 && field->dimension() == 3) {
      const std::vector<double>& z = field->component(2);
      if (std::any_of(z.begin(), z.end(), [](double c) { return c != 0.0; })) {
        throw std::logic_error("Particles::setDimension(2) would drop a non-zero z");
      }
    }
  }
  for (VectorField* field : {&x, &v, &f, &vHalf}) field->setDimension(dimension);
}

void Particles::resizeOwned(size_t n) {
  clear();
  forEachField([n](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    field.assign(n, T{});
  });
  owned_ = n;
}

void Particles::resizeAll(size_t n) {
  forEachField([n](auto& field) { field.resize(n); });
}

size_t Particles::bytesPerParticle(int dimension) {
  Particles empty;
  empty.setDimension(dimension);
  size_t bytes = 0;
  empty.forEachField([&bytes](const auto& field) {
    bytes += sizeof(typename std::decay_t<decltype(field)>::value_type);
  });
  return bytes;
}

void Particles::reserve(size_t n) {
  forEachField([n](auto& field) { field.reserve(n); });
}

size_t Particles::addOwned(std::int64_t newId, int newType, const Vec3& position, double newMass,
                           double newRho) {
  if (ghosts() != 0) throw std::logic_error("Particles::addOwned with ghosts present");
  const size_t i = size();
  resizeAll(i + 1);
  setAppended(i, newId, newType, position, newMass, newRho);
  return owned_++;
}

void Particles::setAppended(size_t i, std::int64_t newId, int newType, const Vec3& position,
                            double newMass, double newRho) {
  id[i] = newId;
  type[i] = newType;
  groupMask[i] = 1u;
  x[i] = position;  // new entries of the other fields are zero
  mass[i] = newMass;
  rho[i] = rhoHalf[i] = newRho;
  cv[i] = 1.0;
}

void Particles::removeOwned(const std::vector<bool>& remove) {
  clearGhosts();
  forEachField([&](auto& field) { compact(field, remove); });
  owned_ = id.size();
}

void Particles::permuteOwned(const std::vector<std::uint32_t>& order) {
  if (order.size() != owned_) throw std::logic_error("Particles::permuteOwned: wrong size");
  clearGhosts();
  forEachField([&](auto& field) { permute(field, order); });
}

void Particles::clearGhosts() {
  resizeAll(owned_);
  ghostSource.clear();
  ghostShift.clear();
  halo.clear();
}

void Particles::appendOwned(size_t n) {
  clearGhosts();
  resizeAll(owned_ + n);
  owned_ += n;
}

void Particles::addGhosts(size_t n) {
  resizeAll(size() + n);
}

void Particles::addGhost(std::uint32_t source, const Vec3& shift) {
  const size_t g = size();
  resizeAll(g + 1);
  ghostSource.push_back(source);
  ghostShift.push_back(shift);
  forEachField([&](auto& field) { field[g] = field[source]; });
  x[g] += shift;
}

void Particles::refreshPeriodicGhosts() {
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
  const int keep = dimension();
  *this = Particles();
  setDimension(keep);
}

}  // namespace sph
