#include "fixes/fix_sph_density.h"

#include <fmt/format.h>

#include "parallel/domain_exchange.h"
#include "sph/force_loop.h"
#include "state/run_context.h"

namespace sph {

void FixSphDensityContinuity::contribute(PhysicsConfig& config) const {
  config.continuity = true;
}

std::string FixSphDensityKernelSum::describe() const {
  switch (kind_) {
    case Kind::Summation:
      break;
    case Kind::Shepard:
      return fmt::format("sph/density/corr shepard every {}", every_);
    case Kind::LammpsQuadric:
      return fmt::format("sph/density/summation quadric every {}{}", every_,
                         types_.empty() ? std::string() : " over types " + typeListText(types_));
  }
  return fmt::format("sph/density/summation every {}", every_);
}

void FixSphDensityKernelSum::contribute(PhysicsConfig& config) const {
  // A summation runs over the pair loop's cluster pairs where it has them (and otherwise the
  // index list, which the pair loop then has); Shepard's filter needs the list.
  if (kind_ == Kind::Shepard) config.neighborList = true;
  config.neighborsBeforeForces = true;
}

void FixSphDensityKernelSum::updateDensity(RunContext& context) {
  if (context.system.step % every_ != 0) return;
  Particles& P = context.system.particles;
  const bool quadric = kind_ == Kind::LammpsQuadric;
  if (kind_ != Kind::Shepard && context.clusters) {
    summationDensity(P, *context.clusters, context.pair(), context.dimension(), groupBit(), quadric,
                     arrays_, types_);
  } else if (kind_ != Kind::Shepard) {
    summationDensity(P, context.neighbors, context.pair(), context.dimension(), groupBit(), quadric,
                     types_);
  } else {
    shepardDensity(P, context.neighbors, context.pair(), context.dimension(), groupBit());
  }
  refreshGhosts(P);
}

std::string FixSphDensityDiffusion::describe() const {
  return fmt::format("sph/density/diffusion delta = {}{}", delta_,
                     hydrostatic_ ? ", hydrostatic (Fourtakas et al. 2019)" : "");
}

void FixSphDensityDiffusion::contribute(PhysicsConfig& config) const {
  config.diffusionDelta = delta_;
  config.diffusionHydrostatic = hydrostatic_;
}

}  // namespace sph
