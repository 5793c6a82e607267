#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

struct System;

// A compute: a quantity derived from the particles, used as c_ID in thermo output (global
// scalars) or in dumps (per-particle values).
class Compute {
 public:
  Compute(std::string id, std::string group, std::uint32_t groupBit)
      : id_(std::move(id)), group_(std::move(group)), groupBit_(groupBit) {}
  virtual ~Compute() = default;

  const std::string& id() const { return id_; }
  const std::string& group() const { return group_; }
  std::uint32_t groupBit() const { return groupBit_; }

  virtual std::string style() const = 0;
  virtual std::string describe() const = 0;
  virtual bool perParticle() const = 0;
  // Whether the global value grows with the particles (a sum): thermo_modify norm yes then
  // prints it per particle.
  virtual bool extensive() const { return false; }
  // Global value (perParticle() == false).
  virtual double scalar(const System& system) const = 0;
  // One value per owned particle (perParticle() == true); 0 outside the group.
  virtual std::vector<double> values(const System& system) const = 0;

 private:
  std::string id_, group_;
  std::uint32_t groupBit_;
};

}  // namespace sph
