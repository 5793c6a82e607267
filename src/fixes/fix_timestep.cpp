#include "fixes/fix_timestep.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "fixes/timestep_limit.h"
#include "io/binary_stream.h"
#include "run/run_context.h"

namespace sph {

std::string FixDtSph::describe() const {
  return dtMax_ ? fmt::format("dt/sph CFL = {}, max {} s", cfl_, *dtMax_)
                : fmt::format("dt/sph CFL = {}", cfl_);
}

void FixDtSph::endOfStep(RunContext& context) {
  double dt = timestepLimit(context.system).stable(cfl_);
  if (dtMax_) dt = std::min(dt, *dtMax_);
  if (std::isfinite(dt) && dt > 0.0) context.system.dt = dt;
}

std::string FixCheckTimestepSph::describe() const {
  return fmt::format("check/timestep/sph every {} steps, fraction {}", every_, fraction_);
}

void FixCheckTimestepSph::endOfStep(RunContext& context) {
  if (context.system.step % every_ == 0) check(context);
}

void FixCheckTimestepSph::check(RunContext& context) {
  const System& s = context.system;
  const TimestepLimit limit = timestepLimit(s);
  const bool acoustic = limit.acoustic <= limit.force;
  const double stable = limit.stable(1.0);
  const std::int64_t particle = acoustic ? limit.acousticId : limit.forceId;
  const std::string cause =
      stable == 0.125 * limit.viscous      ? std::string("the viscous condition h^2/(8 nu)")
      : stable == 0.125 * limit.conduction ? std::string("the conduction condition h^2/(8 D)")
      : acoustic ? fmt::format("the acoustic condition at particle {} (c + |v| = {:.6g} m/s)",
                               particle, s.pair->h / limit.acoustic)
                 : fmt::format("the force condition at particle {} (|a| = {:.6g} m/s^2)", particle,
                               s.pair->h / (limit.force * limit.force));
  if (s.dt > stable) {
    throw RunError(
        fmt::format("step {}: time step {:.6g} s is above the stability limit "
                    "{:.6g} s set by {} (fix {} check/timestep/sph)",
                    s.step, s.dt, stable, cause, id()));
  }
  if (s.dt > fraction_ * stable && !warned_) {
    context.log.warning(
        fmt::format("step {}: time step {:.6g} s is {:.0f}% of the stability "
                    "limit {:.6g} s set by {} (fix {} warns above {:.0f}%)",
                    s.step, s.dt, 100.0 * s.dt / stable, stable, cause, id(), 100.0 * fraction_));
    warned_ = true;
  }
}

void FixCheckTimestepSph::writeState(BinaryWriter& out) const {
  out.boolean(warned_);
}
void FixCheckTimestepSph::readState(BinaryReader& in) {
  warned_ = in.boolean();
}

}  // namespace sph
