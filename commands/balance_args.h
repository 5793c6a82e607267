#pragma once
// What balance and fix balance share: THRESH shift DIMS NITER STOPTHRESH.
#include <fmt/format.h>

#include "app/session.h"
#include "parallel/balance.h"
#include "shell/args.h"

namespace sph::commands {

inline constexpr std::string_view kBalanceUsage = "THRESH shift DIMS NITER STOPTHRESH";

// Words first .. first + 4.
inline BalanceParams balanceParams(const Session& session, const Args& args, size_t first) {
  BalanceParams p;
  p.threshold = args.real(first, "THRESH, an imbalance factor >= 1 (max / mean particles)");
  if (!(p.threshold >= 1.0)) {
    args.fail(first, "THRESH, an imbalance factor >= 1 (max / mean particles)");
  }
  args.choice(first + 1, {"shift"}, "shift (the only balance style)");
  const std::string& dims = args.word(first + 2, "DIMS, the directions to cut anew (x, y, xy...)");
  const int dimension = session.system().dimension;
  const std::string allowed = dimension == 2 ? "xy" : "xyz";
  for (char c : dims) {
    const size_t d = allowed.find(c);
    if (d == std::string::npos || p.dims[d]) {
      args.fail(first + 2, fmt::format("DIMS, each of {} at most once",
                                       dimension == 2 ? "x and y (2D)" : "x, y and z"));
    }
    p.dims[d] = true;
  }
  if (dims.empty()) args.fail(first + 2, "DIMS, the directions to cut anew (x, y, xy...)");
  const std::int64_t n = args.positiveInteger(first + 3, "NITER, a positive number of steps");
  if (n > 1000) args.fail(first + 3, "NITER, at most 1000 bisection steps");
  p.iterations = static_cast<int>(n);
  p.stopThreshold = args.real(first + 4, "STOPTHRESH, an imbalance factor >= 1");
  if (!(p.stopThreshold >= 1.0)) args.fail(first + 4, "STOPTHRESH, an imbalance factor >= 1");
  return p;
}

}  // namespace sph::commands
