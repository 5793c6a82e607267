#pragma once
#include <optional>

#include "state/fix.h"

namespace sph {

// fix dt/sph CFL [max DTMAX]: sets the next step's Δt to the stable step of the current
// state (timestep_limit.h) with the acoustic and force conditions scaled by CFL, capped at
// DTMAX.
class FixDtSph : public Fix {
 public:
  FixDtSph(std::string id, std::string group, std::uint32_t bit, double cfl,
           std::optional<double> dtMax)
      : Fix(std::move(id), std::move(group), bit), cfl_(cfl), dtMax_(dtMax) {}
  std::string style() const override { return "dt/sph"; }
  std::string describe() const override;
  void setup(RunContext& context) override { endOfStep(context); }
  void endOfStep(RunContext& context) override;

 private:
  double cfl_;
  std::optional<double> dtMax_;
};

// fix dt/reset N TMIN TMAX XMAX [emax EMAX] (LAMMPS's): every N steps (and at the start of a
// run) the largest Δt, within [TMIN, TMAX], in which no particle of the group would move
// more than XMAX (m) from its velocity and force, nor, with EMAX, change its kinetic energy
// by more than EMAX. f_ID is the last step at which it changed Δt.
class FixDtReset : public Fix {
 public:
  struct Params {
    int every = 1;
    std::optional<double> dtMin, dtMax, energyMax;
    double distanceMax = 0.0;
  };
  FixDtReset(std::string id, std::string group, std::uint32_t bit, Params params)
      : Fix(std::move(id), std::move(group), bit), p_(params) {}
  std::string style() const override { return "dt/reset"; }
  std::string describe() const override;
  void setup(RunContext& context) override { reset(context); }
  void endOfStep(RunContext& context) override;
  std::optional<double> scalar(const System&) const override {
    return static_cast<double>(lastChange_);
  }
  void writeState(BinaryWriter& out) const override;
  void readState(BinaryReader& in) override;

 private:
  void reset(RunContext& context);
  Params p_;
  std::int64_t lastChange_ = 0;
};

// fix check/timestep/sph N FRACTION: every N steps compares Δt with the stability limit
// (CFL = 1): a warning above FRACTION of it, an error above it.
class FixCheckTimestepSph : public Fix {
 public:
  FixCheckTimestepSph(std::string id, std::string group, std::uint32_t bit, int every,
                      double fraction)
      : Fix(std::move(id), std::move(group), bit), every_(every), fraction_(fraction) {}
  std::string style() const override { return "check/timestep/sph"; }
  std::string describe() const override;
  void setup(RunContext& context) override { check(context); }
  void endOfStep(RunContext& context) override;
  void writeState(BinaryWriter& out) const override;
  void readState(BinaryReader& in) override;

 private:
  void check(RunContext& context);
  int every_;
  double fraction_;
  bool warned_ = false;
};

}  // namespace sph
