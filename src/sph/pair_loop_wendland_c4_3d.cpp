// The pair loop for the Wendland C4 kernel in 3D: each compiled combination of terms and the
// generic loop, over both traversals.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<WendlandC4Kernel<3>>(Traversal, unsigned);
template VirialFunction selectVirial<WendlandC4Kernel<3>>(Traversal);
}  // namespace sph::pair_loop
