#include "run/one_mass.h"

#include <algorithm>
#include <limits>

namespace sph {

bool oneMassEverywhere(const Particles& P, const Communicator& comm) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const size_t n = P.owned();
  for (size_t i = 0; i < n; ++i) lo = std::min(lo, P.mass[i]), hi = std::max(hi, P.mass[i]);
  lo = comm.min(lo), hi = comm.max(hi);
  return lo == hi || lo > hi;
}

}  // namespace sph
