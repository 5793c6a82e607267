#include "run/step_rollback.h"

#include <algorithm>

#include "core/capacity_bytes.h"
namespace sph {

namespace {
// The first n values of each field into its copy, all in one parallel region: a region per
// field would cost every thread a barrier each.
struct FieldCopy {
  const std::vector<double>* from;
  std::vector<double>* to;
};

void copyOwned(const std::vector<FieldCopy>& copies, size_t n) {
  for (const FieldCopy& c : copies) c.to->resize(n);
  const std::int64_t count = static_cast<std::int64_t>(n);
#pragma omp parallel
  for (const FieldCopy& c : copies) {
    const double* from = c.from->data();
    double* to = c.to->data();
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < count; ++i) to[i] = from[i];
  }
}

void addCopies(const VectorField& from, VectorField& to, std::vector<FieldCopy>& copies) {
  to.setDimension(from.dimension());
  for (int d = 0; d < from.dimension(); ++d)
    copies.push_back({&from.component(d), &to.component(d)});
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
  std::vector<FieldCopy> copies;
  addCopies(P.x, x_, copies);
  addCopies(P.v, v_, copies);
  copies.push_back({&P.rho, &rho_});
  copies.push_back({&P.p, &p_});
  if (energy) copies.push_back({&P.e, &e_});
  copyOwned(copies, P.owned());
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

size_t StepRollback::memoryBytes() const {
  size_t bytes = x_.capacityBytes() + v_.capacityBytes() + capacityBytes(rho_) + capacityBytes(e_) +
                 capacityBytes(p_) + capacityBytes(scratch_);
  if (whole_) whole_->forEachFieldBytes([&bytes](const char*, size_t b) { bytes += b; });
  return bytes;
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
