#include "particles/groups.h"

namespace sph {

Groups::Groups() : names_{"all"} {}

std::optional<std::uint32_t> Groups::bit(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (!name.empty() && names_[i] == name) return 1u << i;
  }
  return std::nullopt;
}

std::optional<std::uint32_t> Groups::define(const std::string& name) {
  if (auto b = bit(name)) return b;
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i].empty()) return names_[i] = name, 1u << i;
  }
  if (names_.size() >= 32) return std::nullopt;
  names_.push_back(name);
  return 1u << (names_.size() - 1);
}

void Groups::remove(const std::string& name) {
  for (size_t i = 1; i < names_.size(); ++i) {
    if (names_[i] == name) names_[i].clear();
  }
}

std::optional<Groups> Groups::fromSlots(std::vector<std::string> slots) {
  if (slots.empty() || slots.size() > 32 || slots[0] != "all") return std::nullopt;
  for (size_t i = 1; i < slots.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (!slots[i].empty() && slots[i] == slots[j]) return std::nullopt;
    }
  }
  Groups groups;
  groups.names_ = std::move(slots);
  return groups;
}

std::vector<std::string> Groups::names() const {
  std::vector<std::string> out;
  for (const auto& n : names_) {
    if (!n.empty()) out.push_back(n);
  }
  return out;
}

}  // namespace sph
