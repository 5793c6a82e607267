#pragma once
#include "sph/equation_of_state.h"
#include "state/fix.h"

namespace sph {

// fix sph/pressure: the equation of state of a group. Sets P and c once per particle per
// step. For Tait and relativ fluids a density outside [0.5, 2] ρ0 stops the run (weak
// compressibility has broken down: the step is too large or the sound speed too low).
class FixSphPressure : public Fix {
 public:
  FixSphPressure(std::string id, std::string group, std::uint32_t bit, EosParams eos)
      : Fix(std::move(id), std::move(group), bit), eos_(eos) {}
  std::string style() const override { return "sph/pressure"; }
  std::string describe() const override;
  void contribute(PhysicsConfig& config) const override;
  void preForce(RunContext& context) override;
  const EosParams& eos() const { return eos_; }

 private:
  void checkTemperatures(const RunContext& context) const;
  EosParams eos_;
};

}  // namespace sph
