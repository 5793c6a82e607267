// The pair loop for the Wendland C4 kernel in 2D: over cluster pairs for each combination of terms
// compiled for its kernel, and the generic loop over both traversals.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<WendlandC4Kernel<2>>(Traversal, unsigned, bool);
template VirialFunction selectVirial<WendlandC4Kernel<2>>(Traversal);
}  // namespace sph::pair_loop
