#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "core/capacity_bytes.h"

namespace sph {

using Vec3 = Eigen::Vector3d;

// A per-particle vector quantity (position, velocity, force) stored as one contiguous array
// per component, and only as many components as the scene has dimensions: a 2D scene stores,
// copies, integrates and checks no z, whose value is 0 by definition. Reading element i gives
// a Vec3 (z = 0 in 2D); element i of a mutable field is a reference that writes the scene's
// components back and ignores z in 2D. Loops that matter for speed use the component arrays.
class VectorField {
 public:
  class Ref;

  explicit VectorField(int dimension = 3) { setDimension(dimension); }  // empty

  int dimension() const { return dimension_; }
  // 2 or 3. Going from 3 to 2 drops z; from 2 to 3 adds z = 0.
  void setDimension(int dimension) {
    if (dimension != 2 && dimension != 3) throw std::logic_error("VectorField: dimension 2 or 3");
    if (dimension == dimension_) return;
    dimension_ = dimension;
    if (dimension == 2) {
      std::vector<double>().swap(c_[2]);
    } else {
      c_[2].assign(c_[0].size(), 0.0);
    }
  }

  size_t size() const { return c_[0].size(); }
  bool empty() const { return c_[0].empty(); }
  void resize(size_t n) {
    for (int d = 0; d < dimension_; ++d) c_[d].resize(n, 0.0);
  }
  void assign(size_t n, const Vec3& value) {
    for (int d = 0; d < dimension_; ++d) c_[d].assign(n, value[d]);
  }
  void push_back(const Vec3& value) {
    for (int d = 0; d < dimension_; ++d) c_[d].push_back(value[d]);
  }
  void clear() {
    for (auto& c : c_) c.clear();
  }
  // A copy of elements 0 .. n-1.
  VectorField prefix(size_t n) const {
    VectorField out(dimension_);
    for (int d = 0; d < dimension_; ++d) out.c_[d].assign(c_[d].begin(), c_[d].begin() + n);
    return out;
  }
  // Elements 0 .. from.size()-1 become those of `from`, of the same dimension.
  void setPrefix(const VectorField& from) {
    if (from.dimension_ != dimension_ || from.size() > size()) {
      throw std::logic_error("VectorField::setPrefix: another dimension or too long");
    }
    for (int d = 0; d < dimension_; ++d)
      std::copy(from.c_[d].begin(), from.c_[d].end(), c_[d].begin());
  }

  Vec3 operator[](size_t i) const { return {c_[0][i], c_[1][i], dimension_ == 3 ? c_[2][i] : 0.0}; }
  inline Ref operator[](size_t i);

  // Component d (< dimension()) of every element.
  std::vector<double>& component(int d) { return c_[checked(d)]; }
  const std::vector<double>& component(int d) const { return c_[checked(d)]; }
  // The component arrays' data, nullptr beyond the scene's dimension: for loops that index
  // x[d][i] with d < dimension().
  std::array<double*, 3> pointers() {
    return {c_[0].data(), c_[1].data(), dimension_ == 3 ? c_[2].data() : nullptr};
  }
  std::array<const double*, 3> pointers() const {
    return {c_[0].data(), c_[1].data(), dimension_ == 3 ? c_[2].data() : nullptr};
  }
  // f(component array) for each of the scene's components.
  template <typename F>
  void forEachComponent(F&& f) {
    for (int d = 0; d < dimension_; ++d) f(c_[d]);
  }
  template <typename F>
  void forEachComponent(F&& f) const {
    for (int d = 0; d < dimension_; ++d) f(c_[d]);
  }

  // The bytes its component arrays hold (their capacity, the unused z of 2D included).
  size_t capacityBytes() const { return sph::capacityBytes(c_); }

  bool operator==(const VectorField& other) const {
    return dimension_ == other.dimension_ && c_ == other.c_;
  }

 private:
  int checked(int d) const {
    if (d < 0 || d >= dimension_) {
      throw std::logic_error("VectorField: component beyond the scene's dimension");
    }
    return d;
  }
  std::array<std::vector<double>, 3> c_;
  int dimension_ = 3;  // c_[2] is empty in 2D
};

// Element i of a mutable VectorField.
class VectorField::Ref {
 public:
  Ref(VectorField& field, size_t i) : field_(field), i_(i) {}
  Ref(const Ref&) = default;

  Vec3 vec() const { return static_cast<const VectorField&>(field_)[i_]; }
  operator Vec3() const { return vec(); }

  Ref& operator=(const Vec3& value) {
    for (int d = 0; d < field_.dimension_; ++d) field_.c_[d][i_] = value[d];
    return *this;
  }
  Ref& operator=(const Ref& other) { return *this = other.vec(); }
  Ref& operator+=(const Vec3& value) {
    for (int d = 0; d < field_.dimension_; ++d) field_.c_[d][i_] += value[d];
    return *this;
  }
  Ref& operator-=(const Vec3& value) {
    for (int d = 0; d < field_.dimension_; ++d) field_.c_[d][i_] -= value[d];
    return *this;
  }
  // Component d, which must be one of the scene's.
  double& operator[](int d) const { return field_.c_[field_.checked(d)][i_]; }

  double x() const { return field_.c_[0][i_]; }
  double y() const { return field_.c_[1][i_]; }
  double z() const { return field_.dimension_ == 3 ? field_.c_[2][i_] : 0.0; }
  double squaredNorm() const { return vec().squaredNorm(); }
  double norm() const { return vec().norm(); }
  bool allFinite() const { return vec().allFinite(); }

 private:
  VectorField& field_;
  size_t i_;
};

inline VectorField::Ref VectorField::operator[](size_t i) {
  return Ref(*this, i);
}

// Arithmetic on elements gives Vec3 (Eigen's templates do not see the conversion).
inline Vec3 operator+(const VectorField::Ref& a, const Vec3& b) {
  return a.vec() + b;
}
inline Vec3 operator+(const Vec3& a, const VectorField::Ref& b) {
  return a + b.vec();
}
inline Vec3 operator-(const VectorField::Ref& a, const Vec3& b) {
  return a.vec() - b;
}
inline Vec3 operator-(const Vec3& a, const VectorField::Ref& b) {
  return a - b.vec();
}
inline Vec3 operator-(const VectorField::Ref& a, const VectorField::Ref& b) {
  return a.vec() - b.vec();
}
inline Vec3 operator*(double s, const VectorField::Ref& a) {
  return s * a.vec();
}
inline Vec3 operator/(const VectorField::Ref& a, double s) {
  return a.vec() / s;
}
inline bool operator==(const VectorField::Ref& a, const Vec3& b) {
  return a.vec() == b;
}
inline bool operator==(const VectorField::Ref& a, const VectorField::Ref& b) {
  return a.vec() == b.vec();
}

}  // namespace sph
