#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sph {

// Named particle groups, each one bit of Particles::groupMask. `all` is bit 0 and always
// exists; at most 32 groups, as in LAMMPS.
class Groups {
 public:
  Groups();
  std::optional<std::uint32_t> bit(const std::string& name) const;  // the mask bit
  // Returns the bit of a new or existing group; nullopt when all 32 are in use.
  std::optional<std::uint32_t> define(const std::string& name);
  void remove(const std::string& name);
  std::vector<std::string> names() const;

 private:
  std::vector<std::string> names_;  // index = bit number; "" = free slot
};

}  // namespace sph
