#pragma once
#include "domain/lattice.h"
#include "sph/pair_sph_params.h"

namespace sph {

// The particle mass m for which the summation density of a particle in the bulk of the
// lattice is exactly rho0: m = rho0 / Σ_b W(|x_0 - x_b|), the sum over every lattice point
// x_b within the kernel support 2h of basis point 0 (itself included). `dim` picks the
// kernel normalisation and, for 2D, the z = 0 plane of the lattice. (`set ... mass auto`.)
double massForDensity(const Lattice& lattice, KernelKind kernel, int dim, double h, double rho0);

// The number of lattice points the kernel sum visits (the cells within 2h, plus two), which
// grows as (2h / spacing)^dim: callers refuse an H of thousands of spacings before summing.
double latticeKernelSumPoints(const Lattice& lattice, int dim, double h);

// The kernel sum Σ_b W(|x_0 - x_b|) itself (1/m^dim), the number density of the lattice as
// the kernel sees it.
double latticeKernelSum(const Lattice& lattice, KernelKind kernel, int dim, double h);

}  // namespace sph
