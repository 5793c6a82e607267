#include "sph/force_loop.h"

#include <algorithm>
#include <vector>

#include "sph/kernels.h"
#include "sph/pair_loop.h"

namespace sph {

using namespace pair_loop;

namespace {
// New densities of the group's owned particles from kernel sums over the list, self
// included: Σ_b m_b W_ab, divided for Shepard by Σ_b (m_b/ρ_b) W_ab (only computed then).
// All are computed from the old densities before any is replaced.
template <typename Kernel, bool Shepard>
void kernelSumDensity(Particles& P, const NeighborList& list, double h, std::uint32_t groupBit) {
  const Kernel kernel(h);
  const double w0 = kernel.W(0.0);
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  std::vector<double> rho(P.rho.begin(), P.rho.begin() + n);
#pragma omp parallel for schedule(dynamic, 128)
  for (std::int64_t a = 0; a < n; ++a) {
    if (!(P.groupMask[a] & groupBit)) continue;
    double m = P.mass[a] * w0, volume = Shepard ? P.mass[a] / P.rho[a] * w0 : 0.0;
    for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
      const double w = kernel.W((P.x[a] - P.x[*it]).norm());
      m += P.mass[*it] * w;
      if constexpr (Shepard) volume += P.mass[*it] / P.rho[*it] * w;
    }
    rho[a] = Shepard ? m / volume : m;
  }
  std::copy(rho.begin(), rho.end(), P.rho.begin());
}
}  // namespace

namespace {
// The loop for the scene's terms over either neighbour structure.
void pairForces(Particles& P, const NeighborList* list, const NeighborRanges* ranges,
                const PairSphParams& pair, const PhysicsConfig& config, int dimension,
                double deltaP, PairArrays& arrays) {
  unsigned terms = 0;
  PairArrays::Needs needs;
  LoopData data{arrays, list, ranges, P, Reactions{}, pair.h, 0, 0, 0, 0, 0, 0, 0};
  if (pair.artVisc) {
    terms |= kArtVisc;
    data.alpha = pair.artVisc->alpha, data.beta = pair.artVisc->beta;
    data.cab = pair.artVisc->soundSpeed, data.eta2 = pair.artVisc->eta2;
  }
  if (pair.tensCorr) {
    terms |= kTensCorr;
    data.invWdp = 1.0 / kernelValue(pair.kernel, dimension, pair.h, deltaP);
    needs.tensile = true, needs.tensileEpsilon = pair.tensCorr->epsilon;
  }
  if (pair.laminarVisc) terms |= kLaminar, data.nu = pair.laminarVisc->nu;
  if (config.continuity) terms |= kContinuity;
  if (config.energy) terms |= kEnergy;
  if (config.diffusionDelta) {
    terms |= kDiffusion, data.delta = *config.diffusionDelta;
    needs.diffusion = true;
  }
  needs.velocity = terms & (kArtVisc | kLaminar | kContinuity | kEnergy);
  // The cluster traversal reads whole windows of ClusterPairs::kClusterSize entries, ending at
  // the last entry at the latest: a scene with fewer particles gets padding entries.
  const size_t minimum = ClusterPairs::kClusterSize;
  const size_t padding = ranges && P.size() < minimum ? minimum - P.size() : 0;
  arrays.pack(P, dimension, needs, ranges && !ranges->identityOrder() ? &ranges->order() : nullptr,
              padding);
  if (ranges) {
    // Where the sorted order is the particles' own and there are no ghosts (the rebuild sorts
    // the store, so that is so unless a scene has ghosts), the loop sums straight into f, dρ/dt
    // and de/dt, which it overwrites anyway: no arrays of its own. Otherwise arrays sized for
    // the fields this scene sums, so that a 2D scene holds no z and no unused field.
    const bool inPlace = ranges->identityOrder() && P.ghosts() == 0 && padding == 0;
    const auto f = P.f.pointers();
    const auto sums = [&](int field, bool used, double* own) {
      std::vector<double>& sorted = arrays.reactions[static_cast<size_t>(field)];
      if (!used || inPlace) std::vector<double>().swap(sorted);
      if (!used) return static_cast<double*>(nullptr);
      if (inPlace) return own;
      sorted.resize(P.size() + padding);
      return sorted.data();
    };
    data.reactions =
        Reactions{sums(0, true, f[0]), sums(1, true, f[1]), sums(2, dimension == 3, f[2]),
                  sums(3, terms & (kContinuity | kDiffusion), P.drho.data()),
                  sums(4, terms & kEnergy, P.de.data())};
  }
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
    const Traversal traversal = ranges ? Traversal::Clusters : Traversal::List;
    selectLoop<Kernel>(traversal, terms)(data);
  });
}
}  // namespace

void computePairForces(Particles& P, const NeighborRanges& ranges, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP,
                       PairArrays& arrays) {
  pairForces(P, nullptr, &ranges, pair, config, dimension, deltaP, arrays);
}

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP,
                       PairArrays& arrays) {
  pairForces(P, &list, nullptr, pair, config, dimension, deltaP, arrays);
}

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP) {
  PairArrays arrays;
  computePairForces(P, list, pair, config, dimension, deltaP, arrays);
}

void summationDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                      int dimension, std::uint32_t groupBit) {
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, false>(P, list, pair.h, groupBit);
  });
}

void shepardDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                    int dimension, std::uint32_t groupBit) {
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, true>(P, list, pair.h, groupBit);
  });
}

}  // namespace sph
