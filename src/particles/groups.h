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
  // The names by bit number ("" for a free slot), and back (restart files): nullopt unless
  // slot 0 is "all", there are at most 32 and no name repeats.
  const std::vector<std::string>& slots() const { return names_; }
  static std::optional<Groups> fromSlots(std::vector<std::string> slots);

 private:
  std::vector<std::string> names_;  // index = bit number; "" = free slot
};

}  // namespace sph
