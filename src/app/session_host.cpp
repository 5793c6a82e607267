#include "app/session_host.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "app/session.h"
#include "core/communicator.h"
#include "core/error.h"
#include "core/parse_number.h"
#include "output/thermo.h"
#include "state/compute.h"

namespace sph {

namespace {
double fieldValue(const Particles& particles, ParticleField field, size_t i) {
  switch (field) {
    case ParticleField::X:
      return particles.x[i].x();
    case ParticleField::Y:
      return particles.x[i].y();
    case ParticleField::Z:
      return particles.x[i].z();
    case ParticleField::VX:
      return particles.v[i].x();
    case ParticleField::VY:
      return particles.v[i].y();
    case ParticleField::VZ:
      return particles.v[i].z();
    case ParticleField::Rho:
      return particles.rho[i];
    case ParticleField::P:
      return particles.p[i];
    case ParticleField::E:
      return particles.e[i];
    case ParticleField::Mass:
      return particles.mass[i];
    case ParticleField::Id:
      return static_cast<double>(particles.id[i]);
    case ParticleField::Type:
      return particles.type[i];
  }
  return 0.0;
}

int axisIndex(const std::string& arg) {
  return arg[0] - 'x';
}
}  // namespace

template <typename Evaluate>
double SessionExpressionHost::evaluateVariable(const std::string& name, Evaluate&& evaluate) {
  if (!evaluating_.insert(name).second) {
    throw ExpressionError(fmt::format("variable '{}' refers to itself", name), 0);
  }
  try {
    const double value = evaluate();
    evaluating_.erase(name);
    return value;
  } catch (...) {
    evaluating_.erase(name);
    throw;
  }
}

double SessionExpressionHost::variable(const std::string& name) {
  const Variable* v = session_.variables().find(name);
  if (!v) throw ExpressionError(fmt::format("undefined variable 'v_{}'", name), 0);
  switch (v->style) {
    case VariableStyle::Equal:
      return evaluateVariable(name, [&] { return v->expression->evaluate(*this); });
    case VariableStyle::Atom:
      throw ExpressionError(
          fmt::format("atom-style variable 'v_{}' used where one number is needed", name), 0);
    default: {
      const std::string text = v->text();
      if (auto value = parseReal(text)) return *value;
      throw ExpressionError(fmt::format("variable 'v_{}' is not a number ('{}')", name, text), 0);
    }
  }
}

double SessionExpressionHost::variableAt(const std::string& name, size_t i) {
  const Variable* v = session_.variables().find(name);
  if (v && v->style == VariableStyle::Atom) {
    return evaluateVariable(name, [&] { return v->expression->evaluateAt(*this, i); });
  }
  return variable(name);
}

std::optional<double> SessionExpressionHost::keyword(const std::string& name) {
  // Every thermo keyword (step time dt atoms ke rhomin ... ); the run-time ones (cpu, tps,
  // neigh) are 0 outside a run. c_ID is the global value of compute ID, f_ID fix ID's, as in
  // LAMMPS.
  if (name.starts_with("c_") && name.size() > 2) {
    const std::string id = name.substr(2);
    const Compute* compute = session_.system().findCompute(id);
    if (!compute) throw ExpressionError(fmt::format("unknown compute '{}' in '{}'", id, name), 0);
    if (compute->perParticle()) {
      throw ExpressionError(
          fmt::format("compute '{}' ({}) is per-particle, not one number", id, name), 0);
    }
    try {
      return compute->scalar(session_.system());
    } catch (const RunError& e) {
      throw ExpressionError(e.what(), 0);
    }
  }
  if (name.starts_with("f_") && name.size() > 2) {
    const std::string id = name.substr(2);
    const Fix* fix = session_.system().findFix(id);
    if (!fix) throw ExpressionError(fmt::format("unknown fix '{}' in '{}'", id, name), 0);
    if (const auto value = fix->scalar(session_.system())) return *value;
    throw ExpressionError(fmt::format("fix '{}' ({}) gives no number", id, name), 0);
  }
  try {
    return thermoKeyword(session_.system(), RunStats{}, name);
  } catch (const RunError& e) {
    throw ExpressionError(e.what(), 0);
  }
}

std::uint32_t SessionExpressionHost::groupBit(const std::string& group) const {
  const auto bit = session_.system().groups.bit(group);
  if (!bit) throw ExpressionError(fmt::format("unknown group '{}'", group), 0);
  return *bit;
}

double SessionExpressionHost::groupFunction(GroupFunction fn, const std::string& group,
                                            const std::string& arg) {
  const std::uint32_t bit = groupBit(group);
  const Particles& P = session_.system().particles;
  double count = 0.0, mass = 0.0, ke = 0.0;
  Vec3 mx = Vec3::Zero(), mv = Vec3::Zero();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & bit)) continue;
    count += 1.0;
    mass += P.mass[i];
    ke += 0.5 * P.mass[i] * P.v[i].squaredNorm();
    mx += P.mass[i] * P.x[i];
    mv += P.mass[i] * P.v[i];
    lo = lo.cwiseMin(P.x[i]);
    hi = hi.cwiseMax(P.x[i]);
  }
  // Over the particles of every rank.
  const Communicator& comm = world();
  if (comm.parallel()) {
    std::vector<double> sums{count, mass, ke, mx.x(), mx.y(), mx.z(), mv.x(), mv.y(), mv.z()};
    comm.sum(sums);
    count = sums[0], mass = sums[1], ke = sums[2];
    mx = Vec3(sums[3], sums[4], sums[5]), mv = Vec3(sums[6], sums[7], sums[8]);
    for (int d = 0; d < 3; ++d) lo[d] = comm.min(lo[d]), hi[d] = comm.max(hi[d]);
  }
  const auto requireParticles = [&](const char* what) {
    if (count == 0.0)
      throw ExpressionError(fmt::format("{}({}) of an empty group", what, group), 0);
  };
  switch (fn) {
    case GroupFunction::Count:
      return count;
    case GroupFunction::Mass:
      return mass;
    case GroupFunction::Ke:
      return ke;
    case GroupFunction::Xcm:
      requireParticles("xcm");
      if (mass <= 0.0)
        throw ExpressionError(fmt::format("xcm({}) of massless particles", group), 0);
      return mx[axisIndex(arg)] / mass;
    case GroupFunction::Vcm:
      requireParticles("vcm");
      if (mass <= 0.0)
        throw ExpressionError(fmt::format("vcm({}) of massless particles", group), 0);
      return mv[axisIndex(arg)] / mass;
    case GroupFunction::Bound:
      requireParticles("bound");
      return (arg.substr(1) == "min" ? lo : hi)[axisIndex(arg)];
  }
  return 0.0;
}

double SessionExpressionHost::reduce(ReduceOp op, const std::string& group, ParticleField field) {
  const std::uint32_t bit = groupBit(group);
  const Particles& P = session_.system().particles;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  size_t count = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & bit)) continue;
    const double value = fieldValue(P, field, i);
    sum += value, lo = std::min(lo, value), hi = std::max(hi, value), ++count;
  }
  const Communicator& comm = world();
  if (comm.parallel()) {
    sum = comm.sum(sum), lo = comm.min(lo), hi = comm.max(hi);
    count = static_cast<size_t>(comm.sum(static_cast<std::int64_t>(count)));
  }
  if (op == ReduceOp::Sum) return sum;
  if (count == 0) throw ExpressionError(fmt::format("reduce over the empty group '{}'", group), 0);
  if (op == ReduceOp::Min) return lo;
  if (op == ReduceOp::Max) return hi;
  return sum / static_cast<double>(count);
}

double SessionExpressionHost::particleField(ParticleField field, size_t i) {
  const Particles& P = session_.system().particles;
  if (i >= P.owned()) throw ExpressionError(fmt::format("no particle with index {}", i), 0);
  return fieldValue(P, field, i);
}

}  // namespace sph
