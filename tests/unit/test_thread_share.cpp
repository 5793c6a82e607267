// threadShare cuts [0, n) into one contiguous share per thread, in thread order, with sizes
// that differ by at most one: together the shares cover every index exactly once.
#include <omp.h>

#include <catch2/catch.hpp>
#include <vector>

#include "core/thread_share.h"

TEST_CASE("thread shares cover the indices once, in order, evenly", "[unit]") {
  for (const int threads : {1, 2, 3, 7}) {
    for (const std::int64_t n : {0, 1, 5, 6, 7, 1000, 1001}) {
      std::vector<sph::IndexShare> shares(threads);
      int team = 0;
#pragma omp parallel num_threads(threads)
      {
#pragma omp single
        team = omp_get_num_threads();
        shares[omp_get_thread_num()] = sph::threadShare(n);
      }
      shares.resize(team);  // the runtime may give fewer threads than asked
      INFO("n = " << n << ", " << team << " threads");
      CHECK(shares.front().begin == 0);
      CHECK(shares.back().end == n);
      for (int t = 0; t < team; ++t) {
        const std::int64_t size = shares[t].end - shares[t].begin;
        CHECK(size >= n / team);
        CHECK(size <= n / team + 1);
        if (t > 0) CHECK(shares[t].begin == shares[t - 1].end);
      }
    }
  }
}
