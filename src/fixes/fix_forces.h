#pragma once
#include <array>
#include <optional>

#include "particles/particles.h"
#include "state/fix.h"

namespace sph {

// fix gravity MAG vector X Y Z: f += m g, g = MAG (X, Y, Z)/|(X, Y, Z)|.
class FixGravity : public Fix {
 public:
  FixGravity(std::string id, std::string group, std::uint32_t bit, Vec3 acceleration)
      : Fix(std::move(id), std::move(group), bit), g_(acceleration) {}
  std::string style() const override { return "gravity"; }
  std::string describe() const override;
  void postForce(RunContext& context) override;
  // Its acceleration, for δ-SPH's hydrostatic correction.
  void contribute(PhysicsConfig& config) const override;
  // LAMMPS's f_ID of fix gravity: the potential energy -sum m g.x of the group.
  std::optional<double> scalar(const System& system) const override;
  bool scalarIsExtensive() const override { return true; }

 private:
  Vec3 g_;
};

// fix setforce FX|NULL FY|NULL FZ|NULL (set = true) and fix addforce FX FY FZ (N).
class FixSetAddForce : public Fix {
 public:
  FixSetAddForce(std::string id, std::string group, std::uint32_t bit, bool set,
                 std::array<std::optional<double>, 3> components)
      : Fix(std::move(id), std::move(group), bit), set_(set), components_(components) {}
  std::string style() const override { return set_ ? "setforce" : "addforce"; }
  std::string describe() const override;
  void postForce(RunContext& context) override;

 private:
  bool set_;
  std::array<std::optional<double>, 3> components_;
};

// fix enforce2d: zero z force and velocity, so a 2D scene stays in the x-y plane.
class FixEnforce2d : public Fix {
 public:
  using Fix::Fix;
  std::string style() const override { return "enforce2d"; }
  std::string describe() const override { return style(); }
  void postForce(RunContext& context) override;
};

}  // namespace sph
