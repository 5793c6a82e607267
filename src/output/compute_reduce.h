#pragma once
#include <string>
#include <vector>

#include "output/particle_fields.h"
#include "state/compute.h"

namespace sph {

enum class ReduceMode { Sum, Min, Max, Ave };

// What `compute ID G reduce MODE INPUT` says, validated: INPUT is a one-component particle
// field or c_ID of a per-particle compute.
struct ComputeReduceParams {
  ReduceMode mode = ReduceMode::Sum;
  OutputField input;
};

// A global scalar: the sum, minimum, maximum or average of INPUT over the owned particles of
// the group (0 for an empty group).
class ComputeReduce : public Compute {
 public:
  ComputeReduce(std::string id, std::string group, std::uint32_t groupBit,
                ComputeReduceParams params);
  std::string style() const override { return "reduce"; }
  std::string describe() const override;
  bool perParticle() const override { return false; }
  bool extensive() const override { return params_.mode == ReduceMode::Sum; }
  // Throws RunError when INPUT's compute no longer exists.
  double scalar(const System& system) const override;
  // Not per-particle: throws RunError.
  std::vector<double> values(const System& system) const override;
  const ComputeReduceParams& params() const { return params_; }

 private:
  ComputeReduceParams params_;
};

}  // namespace sph
