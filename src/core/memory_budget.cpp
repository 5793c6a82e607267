#include "core/memory_budget.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/communicator.h"

namespace sph {

namespace {
// A "Key: value kB" line of a /proc file, in bytes.
std::optional<double> procKilobytes(const char* file, const std::string& wanted) {
  std::ifstream in(file);
  // Line by line: other lines (Name:, State:) hold words, not numbers.
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string key;
    double value = 0.0;
    if (fields >> key >> value && key == wanted) return value * 1024.0;  // unit: kB (KiB)
  }
  return std::nullopt;
}

std::optional<double> memAvailable() {
  return procKilobytes("/proc/meminfo", "MemAvailable:");
}

// Room under this process's cgroup v2 limit: memory.max - memory.current of its own group.
std::optional<double> cgroupRoom() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, group;
  while (std::getline(self, line)) {
    if (line.rfind("0::", 0) == 0) group = line.substr(3);
  }
  if (group.empty()) return std::nullopt;
  const std::string dir = "/sys/fs/cgroup" + (group == "/" ? std::string() : group);
  std::ifstream maxFile(dir + "/memory.max"), currentFile(dir + "/memory.current");
  std::string max;
  double current = 0.0;
  if (!(maxFile >> max) || max == "max" || !(currentFile >> current)) return std::nullopt;
  std::istringstream number(max);
  double limit = 0.0;
  if (!(number >> limit)) return std::nullopt;
  return std::max(0.0, limit - current);
}
}  // namespace

std::optional<AvailableMemory> availableMemory() {
  const auto system = memAvailable();
  const auto cgroup = cgroupRoom();
  if (cgroup && (!system || *cgroup < *system)) {
    return AvailableMemory{*cgroup, "the cgroup's memory.max"};
  }
  if (system) return AvailableMemory{*system, "MemAvailable"};
  return std::nullopt;
}

std::optional<double> peakResidentBytes() {
  return procKilobytes("/proc/self/status", "VmHWM:");
}

std::optional<double> hugePageResidentBytes() {
  return procKilobytes("/proc/self/smaps_rollup", "AnonHugePages:");
}

std::string bytesText(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.0f} MB", bytes / 1e6);
  return fmt::format("{:.0f} kB", bytes / 1e3);
}

std::optional<std::string> memoryRefusal(double bytes, const std::string& what) {
  std::string why;
  if (world().root()) {
    const auto available = availableMemory();
    if (available && bytes > available->bytes) {
      why = fmt::format("{} about {} of memory; this machine has {} available ({})", what,
                        bytesText(bytes), bytesText(available->bytes), available->source);
    }
  }
  why = world().broadcast(why);
  return why.empty() ? std::nullopt : std::optional<std::string>(why);
}

}  // namespace sph
