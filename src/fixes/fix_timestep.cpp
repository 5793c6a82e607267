#include "fixes/fix_timestep.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/communicator.h"
#include "core/error.h"
#include "fixes/fix_sph_pressure.h"
#include "fixes/timestep_limit.h"
#include "io/binary_stream.h"
#include "state/run_context.h"
#include "state/system.h"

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

std::string FixDtReset::describe() const {
  const auto bound = [](const std::optional<double>& b) {
    return b ? fmt::format("{}", *b) : std::string("NULL");
  };
  std::string out = fmt::format("dt/reset every {} dt in [{}, {}] s, xmax {} m", p_.every,
                                bound(p_.dtMin), bound(p_.dtMax), p_.distanceMax);
  if (p_.energyMax) out += fmt::format(", emax {}", *p_.energyMax);
  return out;
}

void FixDtReset::endOfStep(RunContext& context) {
  if (context.system.step % p_.every == 0) reset(context);
}

// LAMMPS's fix_dt_reset.cpp: per particle the step that moves it XMAX at its speed, or from
// rest under its force, the smaller, shortened until v dt + a dt²/2 is at most XMAX.
void FixDtReset::reset(RunContext& context) {
  System& s = context.system;
  const Particles& P = s.particles;
  const double xmax = p_.distanceMax, inf = std::numeric_limits<double>::infinity();
  double smallest = inf;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    const Vec3 v = P.v[i], f = P.f[i], a = f / P.mass[i];
    const double speed = v.norm(), force = f.norm();
    double dt = inf;
    if (speed > 0.0) dt = xmax / speed;
    if (force > 0.0) dt = std::min(dt, std::sqrt(2.0 * xmax / a.norm()));
    if (p_.energyMax && force * speed > 0.0) dt = std::min(dt, *p_.energyMax / (force * speed));
    if (std::isfinite(dt)) {
      const double moved = (dt * v + 0.5 * dt * dt * a).norm();
      if (moved > xmax) dt *= xmax / moved;
    }
    smallest = std::min(smallest, dt);
  }
  double dt = world().min(smallest);
  if (p_.dtMin) dt = std::max(dt, *p_.dtMin);
  if (p_.dtMax) dt = std::min(dt, *p_.dtMax);
  if (!std::isfinite(dt) || dt == s.dt) return;
  s.dt = dt;
  lastChange_ = s.step;
}

void FixDtReset::writeState(BinaryWriter& out) const {
  out.i64(lastChange_);
}

void FixDtReset::readState(BinaryReader& in) {
  lastChange_ = in.i64();
}

std::string FixCheckTimestepSph::describe() const {
  return fmt::format("check/timestep/sph every {} steps, fraction {}", every_, fraction_);
}

void FixCheckTimestepSph::endOfStep(RunContext& context) {
  if (context.system.step % every_ == 0) check(context);
}

namespace {
// The largest sound speed at the reference density of the scene's equations of state (fix
// sph/pressure), at least artVisc's CAB; 0 where no equation of state has one (ideal gas).
double referenceSignalSpeed(const System& s) {
  double c = 0.0;
  for (const auto& fix : s.fixes) {
    if (const auto* eos = dynamic_cast<const FixSphPressure*>(fix.get())) {
      c = std::max(c, referenceSoundSpeed(eos->eos()));
    }
  }
  if (c > 0.0 && s.pair->artVisc) c = std::max(c, s.pair->artVisc->soundSpeed);
  return c;
}
}  // namespace

void FixCheckTimestepSph::check(RunContext& context) {
  const System& s = context.system;
  const TimestepLimit limit = timestepLimit(s);
  const bool acoustic = limit.acoustic <= limit.force;
  // The integrator's own limit, 0.4 h/c_ref against the state at rest, and the conditions of
  // the present state at CFL 1 (which the impact of a surge may raise for a while without
  // harm; share/validation/README.md, the time-step case).
  const double cRef = referenceSignalSpeed(s);
  const double atRest =
      cRef > 0.0 ? kIntegratorCfl * s.pair->h / cRef : std::numeric_limits<double>::infinity();
  const double stable = std::min(limit.stable(1.0), atRest);
  const std::int64_t particle = acoustic ? limit.acousticId : limit.forceId;
  const std::string cause =
      stable == atRest ? fmt::format("the integrator's limit {} h/c0 at rest (c0 = {:.6g} m/s)",
                                     kIntegratorCfl, cRef)
      : stable == 0.125 * limit.viscous    ? std::string("the viscous condition h^2/(8 nu)")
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
