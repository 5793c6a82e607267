// The pair loop for Lucy's kernel in 2D: each compiled combination of terms and the generic
// loop, over both traversals.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<LucyKernel<2>>(Traversal, unsigned);
template VirialFunction selectVirial<LucyKernel<2>>(Traversal);
}  // namespace sph::pair_loop
