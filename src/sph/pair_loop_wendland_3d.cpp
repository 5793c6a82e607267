// The pair loop for the Wendland kernel in 3D: over cluster pairs for each combination of terms
// compiled for its kernel, and the generic loop over both traversals.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<WendlandKernel<3>>(Traversal, unsigned, bool);
template VirialFunction selectVirial<WendlandKernel<3>>(Traversal);
}  // namespace sph::pair_loop
