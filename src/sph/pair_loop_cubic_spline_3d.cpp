// The pair loop for the CubicSpline kernel in 3D: every combination of terms and traversal.
#include "sph/pair_loop_impl.h"

namespace sph::pair_loop {
template LoopFunction selectLoop<CubicSplineKernel<3>>(Traversal, unsigned);
}  // namespace sph::pair_loop
