// Large allocations are marked for 2 MiB pages (core/large_pages.h).
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "core/large_pages.h"

namespace {
// The VmFlags line of the mapping of this process that holds `address` (/proc/self/smaps).
std::string mappingFlags(const void* address) {
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= at && at < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.substr(8) + " ";
    }
  }
  return "";
}
}  // namespace

TEST_CASE("an allocation of a large array asks for 2 MiB pages", "[unit][memory]") {
  const std::string mode = sph::transparentHugePageMode();
  CHECK((mode == "always" || mode == "madvise" || mode == "never" || mode.empty()));
  // 16 MiB: whole 2 MiB extents however malloc places it.
  const size_t n = size_t{2} << 20;
  auto large = std::make_unique<double[]>(n);
  const std::string flags = mappingFlags(&large[n / 2]);
  REQUIRE_FALSE(flags.empty());
  INFO("VmFlags:" << flags << ", transparent huge pages: " << mode);
  // "hg": the mapping is marked MADV_HUGEPAGE (only where the kernel has transparent huge
  // pages at all: mode not empty).
  const bool marked = flags.find(" hg ") != std::string::npos;
  CHECK(marked == (sph::largePagesAdvised() && !mode.empty()));
}
