#pragma once
// One thread's share of the indices [0, n) inside a parallel region, cut as schedule(static)
// cuts them. For several reductions in one region: a worksharing loop cannot reduce into a
// variable private to its region, but a simd loop over the thread's own share can.
#include <omp.h>

#include <algorithm>
#include <cstdint>

namespace sph {

struct IndexShare {
  std::int64_t begin = 0, end = 0;
};

inline IndexShare threadShare(std::int64_t n) {
  const std::int64_t thread = omp_get_thread_num(), threads = omp_get_num_threads();
  const std::int64_t each = n / threads, extra = n % threads;
  const std::int64_t begin = thread * each + std::min(thread, extra);
  return {begin, begin + each + (thread < extra ? 1 : 0)};
}

}  // namespace sph
