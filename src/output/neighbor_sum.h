#pragma once
#include <vector>

#include "domain/box.h"
#include "particles/particles.h"
#include "sph/pair_sph_params.h"

namespace sph {

// For every owned particle a, the kernel-weighted sum
//   S_a = sum_b weight_b W(|x_a - x_b|, h)
// over the owned particles b within the kernel support 2h, b = a included (ghosts are not
// used). Distances use the first `dimension` coordinates, with the minimum image in the
// box's periodic directions (the box must be longer than 4h there). A cell list of cells no
// smaller than the support finds the neighbours. With weight_b = m_b/rho_b this is the
// Shepard sum sum_b V_b W_ab: 1 in the bulk of a well-resolved fluid, about 1/2 at a free
// surface.
std::vector<double> neighborKernelSum(const Particles& particles, const Box& box, int dimension,
                                      KernelKind kernel, double h,
                                      const std::vector<double>& weight);

}  // namespace sph
