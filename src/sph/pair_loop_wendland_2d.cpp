// The pair loop for the Wendland kernel in 2D: every combination of terms and traversal.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<WendlandKernel<2>>(Traversal, unsigned);
}  // namespace sph::pair_loop
