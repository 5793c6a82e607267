#pragma once
// The pair loop's parts shared by its dispatcher (force_loop.cpp) and the translation units
// that instantiate it, one per kernel and dimension (pair_loop_*.cpp): each instantiates the
// loop for every combination of terms and traversal, and splitting them lets a build compile
// the four in parallel.
#include <array>
#include <cstdint>

#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "particles/particles.h"
#include "sph/kernels.h"
#include "sph/pair_arrays.h"

namespace sph::pair_loop {

// The pair terms a scene can switch on, one bit each: the loop is instantiated for every
// combination so that a term that is off costs nothing.
enum Term : unsigned {
  kArtVisc = 1u << 0,
  kTensCorr = 1u << 1,
  kLaminar = 1u << 2,
  kContinuity = 1u << 3,
  kEnergy = 1u << 4,
  kDiffusion = 1u << 5,
  kAllTerms = 1u << 6,
};

// Where the cluster traversal sums f/m, dρ/dt and de/dt: one entry per sorted position.
struct Reactions {
  double *f0, *f1, *f2, *drho, *de;
};

// Either neighbour structure: the index list (type-filtered scenes) or the cluster pairs.
struct LoopData {
  const PairArrays& A;
  const NeighborList* list;
  const NeighborRanges* ranges;
  Particles& P;         // receives f, drho and de of the owned particles
  Reactions reactions;  // the cluster traversal's sums (sorted order)
  double h;
  // artVisc
  double alpha, beta, cab, eta2;
  // tensCorr: 1/W(Δp)
  double invWdp;
  // laminarVisc
  double nu;
  // δ-SPH
  double delta;
};

using LoopFunction = void (*)(const LoopData&);

enum class Traversal { List, Clusters };

// The loop for (Kernel, traversal, terms): a table lookup in the kernel's translation unit.
template <typename Kernel>
LoopFunction selectLoop(Traversal traversal, unsigned terms);
extern template LoopFunction selectLoop<WendlandKernel<2>>(Traversal, unsigned);
extern template LoopFunction selectLoop<WendlandKernel<3>>(Traversal, unsigned);
extern template LoopFunction selectLoop<CubicSplineKernel<2>>(Traversal, unsigned);
extern template LoopFunction selectLoop<CubicSplineKernel<3>>(Traversal, unsigned);

}  // namespace sph::pair_loop
