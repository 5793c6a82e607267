#include "run/step_rollback.h"

#include <algorithm>

namespace sph {

namespace {
template <typename T>
void copyOwned(const std::vector<T>& from, size_t n, std::vector<T>& to) {
  to.resize(n);
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) to[i] = from[i];
}

void copyOwned(const VectorField& from, size_t n, VectorField& to) {
  to.setDimension(from.dimension());
  to.resize(n);
  for (int d = 0; d < from.dimension(); ++d) copyOwned(from.component(d), n, to.component(d));
}

template <typename T>
void putBack(const std::vector<T>& saved, std::vector<T>& field) {
  std::copy(saved.begin(), saved.end(), field.begin());
}

void putBack(const VectorField& saved, VectorField& field) {
  field.setPrefix(saved);
}

template <typename T>
void reorder(std::vector<T>& field, const std::vector<std::uint32_t>& order,
             std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (size_t k = 0; k < order.size(); ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}
}  // namespace

void StepRollback::save(const Particles& P, bool energy) {
  whole_.reset();
  energy_ = energy;
  const size_t n = P.owned();
  copyOwned(P.x, n, x_);
  copyOwned(P.v, n, v_);
  copyOwned(P.rho, n, rho_);
  copyOwned(P.p, n, p_);
  if (energy) copyOwned(P.e, n, e_);
}

void StepRollback::permute(const std::vector<std::uint32_t>& order) {
  if (whole_) return;  // the whole copy keeps its own order
  for (VectorField* field : {&x_, &v_}) {
    field->forEachComponent([&](std::vector<double>& c) { reorder(c, order, scratch_); });
  }
  reorder(rho_, order, scratch_);
  reorder(p_, order, scratch_);
  if (energy_) reorder(e_, order, scratch_);
}

void StepRollback::saveWhole(const Particles& P) {
  if (whole_) return;
  whole_ = P;
  Particles& W = *whole_;
  W.clearGhosts();
  putBack(x_, W.x), putBack(v_, W.v), putBack(rho_, W.rho), putBack(p_, W.p);
  if (energy_) putBack(e_, W.e);
}

void StepRollback::restore(Particles& P) {
  if (whole_) {
    P = std::move(*whole_);
    whole_.reset();
    return;
  }
  P.clearGhosts();
  putBack(x_, P.x), putBack(v_, P.v), putBack(rho_, P.rho), putBack(p_, P.p);
  if (energy_) putBack(e_, P.e);
}

}  // namespace sph
