#pragma once
// The pair loop's parts shared by its dispatcher (force_loop.cpp) and the translation units
// that instantiate it, one per kernel and dimension (pair_loop_*.cpp): each instantiates the
// loop over cluster pairs for the combinations of terms compiled for its kernel, and the
// generic loop over both traversals; splitting them lets a build compile them in parallel.
#include <array>
#include <cstdint>

#include "neighbor/neighbor_list.h"
#include "neighbor/neighbor_ranges.h"
#include "particles/particles.h"
#include "sph/kernels.h"
#include "sph/pair_arrays.h"
#include "sph/pair_terms/pair_term_list.h"

namespace sph::pair_loop {

// The combinations of terms compiled as loops of their own, so that a term that is off costs
// them nothing: those of the examples, the validation cases, the bench and the tests. Any other
// combination runs the generic loop, which evaluates every term (a term that is off gets
// neutral parameters and adds exact zeros) and stores only what the scene's terms produce. A new
// combination that matters for speed is one more entry here.
// Each entry is compiled for one family of kernels: LAMMPS's styles always take Lucy's kernel and
// only they have their terms, while sph's own terms run with sph's kernels. Compiling every
// combination for every kernel would add a third to the build for loops no scene takes; Lucy
// with sph's terms (`pair_style sph lucy ...`) takes the generic loop, as `info` says.
// Each entry is compiled for particles of one mass (PairTerms::OneMass: what a lattice of one
// fluid gives) and, where its scenes need it, for particles of several masses: tanks started
// with the hydrostatic density at one spacing, shock tubes, LAMMPS's styles. Both forms of every
// entry would compile half as many loops again for scenes that do not exist.
enum class KernelFamily { Sph, Lammps };
enum class MassForms { One, OneAndSeveral };
struct CompiledCombination {
  unsigned terms;
  KernelFamily kernels;
  MassForms masses = MassForms::One;
};
inline constexpr CompiledCombination kCompiledTerms[] = {
    // pressure only
    {termBits<PressureTerm>, KernelFamily::Sph},
    // summation density
    {termBits<PressureTerm, ArtificialViscosityTerm>, KernelFamily::Sph},
    // summation density (Taylor–Green)
    {termBits<PressureTerm, LaminarViscosityTerm>, KernelFamily::Sph},
    // summation density (tension)
    {termBits<PressureTerm, TensileCorrectionTerm, LaminarViscosityTerm>, KernelFamily::Sph},
    // the bench without optional terms
    {termBits<PressureTerm, ContinuityTerm>, KernelFamily::Sph},
    // dam breaks, tanks, drops
    {termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm>, KernelFamily::Sph,
     MassForms::OneAndSeveral},
    // the bench's terms sweep
    {termBits<PressureTerm, ArtificialViscosityTerm, TensileCorrectionTerm, ContinuityTerm>,
     KernelFamily::Sph},
    // Poiseuille, Couette, Taylor–Green
    {termBits<PressureTerm, LaminarViscosityTerm, ContinuityTerm>, KernelFamily::Sph},
    // the bench's terms sweep
    {termBits<PressureTerm, ArtificialViscosityTerm, LaminarViscosityTerm, ContinuityTerm>,
     KernelFamily::Sph},
    // δ-SPH dam breaks
    {termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm, DensityDiffusionTerm>,
     KernelFamily::Sph, MassForms::OneAndSeveral},
    // δ-SPH with the hydrostatic correction: tanks and dam breaks
    {termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm, DensityDiffusionTerm,
              HydrostaticDiffusionTerm>,
     KernelFamily::Sph, MassForms::OneAndSeveral},
    // the same with the kernel gradient correction: the hydrostatic tank at h = 1.3 dx
    {termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm, DensityDiffusionTerm,
              HydrostaticDiffusionTerm, GradientCorrectionTerm>,
     KernelFamily::Sph, MassForms::OneAndSeveral},
    // δ-SPH Taylor–Green
    {termBits<PressureTerm, LaminarViscosityTerm, ContinuityTerm, DensityDiffusionTerm>,
     KernelFamily::Sph},
    // shocks (summation density)
    {termBits<PressureTerm, ArtificialViscosityTerm, EnergyTerm>, KernelFamily::Sph,
     MassForms::OneAndSeveral},
    // shocks (continuity)
    {termBits<PressureTerm, ArtificialViscosityTerm, ContinuityTerm, EnergyTerm>, KernelFamily::Sph,
     MassForms::OneAndSeveral},
    // heat conduction in a fixed body (LAMMPS's sph/heatconduction: no force)
    {termBits<HeatConductionTerm>, KernelFamily::Lammps, MassForms::OneAndSeveral},
    // LAMMPS's sph/idealgas
    {termBits<PressureTerm, LocalArtificialViscosityTerm, ContinuityTerm, EnergyTerm>,
     KernelFamily::Lammps, MassForms::OneAndSeveral},
    // LAMMPS's sph/taitwater and sph/taitwater/morris
    {termBits<PressureTerm, LammpsLaminarViscosityTerm, ContinuityTerm, EnergyTerm>,
     KernelFamily::Lammps, MassForms::OneAndSeveral},
};
// The generic loop's template argument, apart from every combination: all terms compiled in,
// each on or off at run time.
inline constexpr unsigned kGeneric = kAllTerms + 1;

// The family of a kernel: Lucy's is LAMMPS's, the others are sph's own.
constexpr KernelFamily familyOf(KernelKind kernel) {
  return kernel == KernelKind::Lucy ? KernelFamily::Lammps : KernelFamily::Sph;
}
template <typename Kernel>
inline constexpr KernelFamily kFamily = KernelFamily::Sph;
template <int Dim>
inline constexpr KernelFamily kFamily<LucyKernel<Dim>> = KernelFamily::Lammps;

// Whether `terms` has a loop of its own for `kernel` over cluster pairs, for particles of one
// mass (`oneMass`) or of several (otherwise, and always over the index list, the generic loop
// runs).
constexpr bool isCompiled(KernelKind kernel, unsigned terms, bool oneMass) {
  for (const CompiledCombination& listed : kCompiledTerms) {
    if (listed.terms == terms && listed.kernels == familyOf(kernel) &&
        (oneMass || listed.masses == MassForms::OneAndSeveral)) {
      return true;
    }
  }
  return false;
}

// Where the cluster traversal sums f/m, dρ/dt and de/dt: one entry per sorted position.
struct Reactions {
  double *f0, *f1, *f2, *drho, *de;
};
// The export slots of the cluster traversal (ClusterPairs::Chunk::exportSlot): per slot, its
// j-cluster's reactions, kClusterSize lanes of each field the loop sums (PairTerms::slotFields,
// at most the dimension's components of f/m, dρ/dt and de/dt).
constexpr size_t slotDoubles(int dimension) {
  return static_cast<size_t>(dimension + 2) * ClusterPairs::kClusterSize;
}

// Either neighbour structure: the index list (type-filtered scenes) or the cluster pairs.
struct LoopData {
  const PairArrays& A;
  const NeighborList* list;
  const NeighborRanges* ranges;
  Particles& P;         // receives f, drho and de of the owned particles
  Reactions reactions;  // the cluster traversal's sums (sorted order)
  double* exports;      // its export slots (slotDoubles(dimension) each)
  unsigned terms;       // the scene's terms (PairTermTypes bits)
  const PairTermSource& source;
};

using LoopFunction = void (*)(const LoopData&);

enum class Traversal { List, Clusters };

// The loop for (Kernel, traversal, terms): its own over cluster pairs where isCompiled, in
// its one-mass form where `oneMass` (PhysicsConfig::oneMass), else the generic one; a table
// lookup in the kernel's translation unit.
template <typename Kernel>
LoopFunction selectLoop(Traversal traversal, unsigned terms, bool oneMass);
extern template LoopFunction selectLoop<WendlandKernel<2>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<WendlandKernel<3>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<WendlandC4Kernel<2>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<QuinticSplineKernel<2>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<WendlandC4Kernel<3>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<QuinticSplineKernel<3>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<CubicSplineKernel<2>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<CubicSplineKernel<3>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<LucyKernel<2>>(Traversal, unsigned, bool);
extern template LoopFunction selectLoop<LucyKernel<3>>(Traversal, unsigned, bool);

// The pair forces' virial Σ_pairs x_ab·f_ab over the owned particles' pairs (each pair half
// from either side), from the same arrays as the loop. `half` is 0.5 at the sorted positions
// of owned particles and 0 elsewhere (the cluster traversal; the list one has owned centres
// only).
using VirialFunction = double (*)(const LoopData&, const double* half);
template <typename Kernel>
VirialFunction selectVirial(Traversal traversal);
extern template VirialFunction selectVirial<WendlandKernel<2>>(Traversal);
extern template VirialFunction selectVirial<WendlandKernel<3>>(Traversal);
extern template VirialFunction selectVirial<WendlandC4Kernel<2>>(Traversal);
extern template VirialFunction selectVirial<QuinticSplineKernel<2>>(Traversal);
extern template VirialFunction selectVirial<WendlandC4Kernel<3>>(Traversal);
extern template VirialFunction selectVirial<QuinticSplineKernel<3>>(Traversal);
extern template VirialFunction selectVirial<CubicSplineKernel<2>>(Traversal);
extern template VirialFunction selectVirial<CubicSplineKernel<3>>(Traversal);
extern template VirialFunction selectVirial<LucyKernel<2>>(Traversal);
extern template VirialFunction selectVirial<LucyKernel<3>>(Traversal);

}  // namespace sph::pair_loop
