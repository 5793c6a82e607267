#include "fixes/fix_forces.h"

#include <fmt/format.h>

#include "core/communicator.h"
#include "core/thread_share.h"
#include "sph/physics_config.h"
#include "state/run_context.h"
#include "state/system.h"

namespace sph {

std::string FixGravity::describe() const {
  // + 0.0 turns -0 into 0 for display.
  return fmt::format("gravity g = ({}, {}, {}) m/s^2", g_.x() + 0.0, g_.y() + 0.0, g_.z() + 0.0);
}

void FixGravity::contribute(PhysicsConfig& config) const {
  config.gravity += g_;
  ++config.gravityFixes;
}

void FixGravity::postForce(RunContext& context) {
  Particles& P = context.system.particles;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  const std::uint32_t bit = groupBit();
  const std::uint32_t* mask = P.groupMask.data();
  const double* mass = P.mass.data();
  const auto f = P.f.pointers();
  const int dimension = P.dimension();
  // Per component and by a select, so that the loop vectorises (a branch per particle, or a
  // Vec3 through the field's accessor, keeps it scalar); one parallel region for all of them.
  // A component of g that is 0 (x, and z in 3D, of the usual vertical gravity) adds nothing
  // and is not passed over.
#pragma omp parallel
  {
    const IndexShare share = threadShare(n);
    for (int d = 0; d < dimension; ++d) {
      double* fd = f[d];
      const double g = g_[d];
      if (g == 0.0) continue;
#pragma omp simd
      for (std::int64_t i = share.begin; i < share.end; ++i) {
        fd[i] = (mask[i] & bit) != 0 ? fd[i] + mass[i] * g : fd[i];
      }
    }
  }
}

std::optional<double> FixGravity::scalar(const System& system) const {
  const Particles& P = system.particles;
  double energy = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit()) energy -= P.mass[i] * g_.dot(P.x[i]);
  }
  return world().sum(energy);
}

std::string FixSetAddForce::describe() const {
  const auto text = [](const std::optional<double>& c) {
    return c ? fmt::format("{}", *c) : std::string("NULL");
  };
  return fmt::format("{} {} {} {} N", style(), text(components_[0]), text(components_[1]),
                     text(components_[2]));
}

void FixSetAddForce::postForce(RunContext& context) {
  Particles& P = context.system.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    for (int d = 0; d < P.dimension(); ++d) {
      if (!components_[d]) continue;
      if (set_) {
        P.f[i][d] = *components_[d];
      } else {
        P.f[i][d] += *components_[d];
      }
    }
  }
}

void FixEnforce2d::postForce(RunContext& context) {
  Particles& P = context.system.particles;
  if (P.dimension() == 2) return;  // the store of a 2D scene has no z to zero
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    P.f[i][2] = 0.0;
    P.v[i][2] = 0.0;
  }
}

}  // namespace sph
