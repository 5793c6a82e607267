#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace sph {

// The bytes a vector holds (its capacity, not its size: what the process keeps), for the
// memory report (`info memory`).
template <typename T>
size_t capacityBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
template <typename T, size_t N>
size_t capacityBytes(const std::array<std::vector<T>, N>& arrays) {
  size_t bytes = 0;
  for (const auto& v : arrays) bytes += capacityBytes(v);
  return bytes;
}

}  // namespace sph
