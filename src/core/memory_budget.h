#pragma once
#include <optional>
#include <string>

namespace sph {

// Memory this process may still take: the kernel's MemAvailable (/proc/meminfo), lowered to
// the room left under a cgroup v2 memory limit where one is set (containers, CI runners).
struct AvailableMemory {
  double bytes = 0.0;
  std::string source;  // "MemAvailable", or "the cgroup's memory.max"
};
// nullopt where neither can be read (not Linux): then nothing is refused.
std::optional<AvailableMemory> availableMemory();

// Why `bytes` cannot be had, or nullopt. `what` names the need with its verb ("900000000
// particles need", "'big.restart' (52.1 GB) needs"), the message goes on "about 171.0 GB of
// memory; this machine has 23.8 GB available (MemAvailable)".
// Commands that create or read particles ask this before they allocate, so that a request far
// beyond the machine is an input error at once rather than a bad_alloc (or the OOM killer)
// minutes later. On several MPI ranks every rank calls it: rank 0's answer is every rank's,
// so that all refuse or none does.
std::optional<std::string> memoryRefusal(double bytes, const std::string& what);

// The most memory this process has had resident (VmHWM of /proc/self/status), or nullopt
// where that cannot be read.
std::optional<double> peakResidentBytes();

// How much of the resident set is in transparent huge pages (AnonHugePages of
// /proc/self/smaps_rollup), or nullopt where that cannot be read.
std::optional<double> hugePageResidentBytes();

// "1.5 GB", "820 MB": bytes for people (powers of 1000, as free -h --si).
std::string bytesText(double bytes);

}  // namespace sph
