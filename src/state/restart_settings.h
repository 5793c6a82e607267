#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

// `restart N FILE` or `restart N FILE1 FILE2`: a restart file every N steps of a run (on the
// steps that are multiples of N), a '*' in FILE replaced by the step; with two files they are
// written in turn, so one complete file always survives a crash while the other is written.
struct RestartSettings {
  std::int64_t every = 0;  // 0: none
  std::vector<std::string> files;
  size_t next = 0;  // the file written next (two files)
};

}  // namespace sph
