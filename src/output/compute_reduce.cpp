#include "output/compute_reduce.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "core/communicator.h"
#include "core/error.h"
#include "state/system.h"

namespace sph {

namespace {
const char* modeName(ReduceMode mode) {
  switch (mode) {
    case ReduceMode::Sum:
      return "sum";
    case ReduceMode::Min:
      return "min";
    case ReduceMode::Max:
      return "max";
    case ReduceMode::Ave:
      return "ave";
  }
  return "sum";
}
}  // namespace

ComputeReduce::ComputeReduce(std::string id, std::string group, std::uint32_t groupBit,
                             ComputeReduceParams params)
    : Compute(std::move(id), std::move(group), groupBit), params_(std::move(params)) {}

std::string ComputeReduce::describe() const {
  return fmt::format("reduce {} {} over group {}", modeName(params_.mode), params_.input.name,
                     group());
}

double ComputeReduce::scalar(const System& system) const {
  std::vector<double> values;
  try {
    values = outputValues(system, params_.input);
  } catch (const RunError& e) {
    throw RunError(fmt::format("compute {}: {}", id(), e.what()));
  }
  const Particles& P = system.particles;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  size_t count = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.groupMask[i] & groupBit())) continue;
    sum += values[i], lo = std::min(lo, values[i]), hi = std::max(hi, values[i]), ++count;
  }
  const Communicator& comm = world();  // over the particles of every rank
  if (comm.parallel()) {
    sum = comm.sum(sum), lo = comm.min(lo), hi = comm.max(hi);
    count = static_cast<size_t>(comm.sum(static_cast<std::int64_t>(count)));
  }
  if (count == 0) return 0.0;
  switch (params_.mode) {
    case ReduceMode::Sum:
      return sum;
    case ReduceMode::Min:
      return lo;
    case ReduceMode::Max:
      return hi;
    case ReduceMode::Ave:
      return sum / static_cast<double>(count);
  }
  return sum;
}

std::vector<double> ComputeReduce::values(const System&) const {
  throw RunError(fmt::format("compute {}: reduce gives one number, not one per particle", id()));
}

}  // namespace sph
