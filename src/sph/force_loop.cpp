#include "sph/force_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <type_traits>
#include <vector>

#include "sph/gradient_correction.h"
#include "sph/kernels.h"
#include "sph/pair_loop.h"

namespace sph {

using namespace pair_loop;

namespace {
// New densities of the group's owned particles from kernel sums over the list, self
// included: Σ_b m_b W_ab, divided for Shepard by Σ_b (m_b/ρ_b) W_ab (only computed then).
// All are computed from the old densities before any is replaced.
// `types` (empty: all) restricts a and b to the types it marks.
template <typename Kernel, bool Shepard>
void kernelSumDensity(Particles& P, const NeighborList& list, double h, std::uint32_t groupBit,
                      const std::vector<std::uint8_t>& types = {}) {
  const Kernel kernel(h);
  const double w0 = kernel.W(0.0);
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  std::vector<double> rho(P.rho.begin(), P.rho.begin() + n);
  const auto summed = [&](size_t i) {
    return types.empty() || types[static_cast<size_t>(P.type[i])] != 0;
  };
#pragma omp parallel for schedule(dynamic, 128)
  for (std::int64_t a = 0; a < n; ++a) {
    if (!(P.groupMask[a] & groupBit) || !summed(static_cast<size_t>(a))) continue;
    double m = P.mass[a] * w0, volume = Shepard ? P.mass[a] / P.rho[a] * w0 : 0.0;
    for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
      if (!summed(*it)) continue;
      const double w = kernel.W((P.x[a] - P.x[*it]).norm());
      m += P.mass[*it] * w;
      if constexpr (Shepard) volume += P.mass[*it] / P.rho[*it] * w;
    }
    rho[a] = Shepard ? m / volume : m;
  }
  for (size_t a = 0; a < rho.size(); ++a) replaceDensity(P, a, rho[a]);
}
}  // namespace

namespace {
// The loop for the scene's terms over either neighbour structure.
void pairForces(Particles& P, const NeighborList* list, const NeighborRanges* ranges,
                const PairSphParams& pair, const PhysicsConfig& config, int dimension,
                double deltaP, PairArrays& arrays, PairLoopPath path, double* virial) {
  const PairTermSource source{pair, config, dimension, deltaP};
  const unsigned terms = PairTermTypes::active(source);
  // Runs take the cluster pairs; the index list, which only tests and checks take, has the
  // generic loop alone, which halves the loops the build compiles.
  const bool generic =
      path == PairLoopPath::Generic || !ranges || !isCompiled(pair.kernel, terms, config.oneMass);
  LoopData data{arrays, list, ranges, P, Reactions{}, nullptr, terms, source};
  // The generic loop, and the virial's pass with its terms, read every array (R = 0 where
  // tensCorr is off).
  const TermReads reads = PairTermTypes::reads(generic || virial ? kAllTerms : terms);
  // The kernel gradient correction's pass reads the volumes; a loop that reads its matrices
  // while the scene has it off gets ½ I.
  const bool corrected = terms & PairTermTypes::bit<GradientCorrectionTerm>();
  PairArrays::Needs needs;
  needs.velocity = reads.velocity, needs.tensile = reads.tensileR;
  needs.soundSpeed = reads.soundSpeed, needs.volume = reads.volume || corrected;
  needs.internalEnergy = reads.internalEnergy;
  needs.gradientCorrection = reads.gradientCorrection;
  if (pair.lammps) needs.pressureOffset = pair.lammps->pressureOffset;
  PairTermTypes::forEach([&]<typename Term>() { Term::configureArrays(needs, source); });
  // The cluster traversal reads whole windows of ClusterPairs::kClusterSize entries, ending at
  // the last entry at the latest: a scene with fewer particles gets padding entries.
  const size_t minimum = ClusterPairs::kClusterSize;
  const size_t padding = ranges && P.size() < minimum ? minimum - P.size() : 0;
  arrays.pack(P, dimension, needs, ranges && !ranges->identityOrder() ? &ranges->order() : nullptr,
              padding);
  if (corrected) {
    if (ranges) {
      computeGradientCorrection(P, *ranges, pair, dimension, arrays);
    } else {
      computeGradientCorrection(P, *list, pair, dimension, arrays);
    }
  }
  if (ranges) {
    // Where the sorted order is the particles' own and there are no ghosts (the rebuild sorts
    // the store, so that is so unless a scene has ghosts), the loop sums straight into f, dρ/dt
    // and de/dt, which it overwrites anyway: no arrays of its own. Otherwise arrays sized for
    // the fields this scene sums, so that a 2D scene holds no z and no unused field. The generic
    // loop sums every field, those the scene has no use for into arrays of their own.
    const bool inPlace = ranges->identityOrder() && P.ghosts() == 0 && padding == 0;
    const auto f = P.f.pointers();
    const auto sums = [&](int field, bool used, bool summed, double* own) {
      std::vector<double>& sorted = arrays.reactions[static_cast<size_t>(field)];
      if (!summed || (inPlace && used)) std::vector<double>().swap(sorted);
      if (!summed) return static_cast<double*>(nullptr);
      if (inPlace && used) return own;
      sorted.resize(P.size() + padding);
      return sorted.data();
    };
    const TermWrites writes = PairTermTypes::writes(terms);
    const bool density = writes.density(), energy = writes.energy;
    arrays.exports.resize(ranges->clusters().exportSlots() * slotDoubles(dimension));
    data.exports = arrays.exports.data();
    data.reactions = Reactions{sums(0, true, true, f[0]), sums(1, true, true, f[1]),
                               sums(2, dimension == 3, dimension == 3, f[2]),
                               sums(3, density, density || generic, P.drho.data()),
                               sums(4, energy, energy || generic, P.de.data())};
  }
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    using Kernel = std::decay_t<decltype(kernel)>;
    const Traversal traversal = ranges ? Traversal::Clusters : Traversal::List;
    selectLoop<Kernel>(traversal, generic ? kGeneric : terms, config.oneMass)(data);
    if (!virial) return;
    std::vector<double> half;
    if (ranges) {
      const std::vector<std::uint32_t>& order = ranges->order();
      half.assign(P.size() + padding, 0.0);
      for (size_t k = 0; k < P.size(); ++k) half[k] = order[k] < P.owned() ? 0.5 : 0.0;
    }
    *virial = selectVirial<Kernel>(traversal)(data, half.data());
  });
}
}  // namespace

std::string describePairLoop(const PairSphParams& pair, const PhysicsConfig& config,
                             int dimension) {
  const unsigned terms = PairTermTypes::active({pair, config, dimension, 0.0});
  std::string names;
  // The pressure force is every scene's but LAMMPS's heat conduction and summation alone: named
  // only where it is missing.
  PairTermTypes::forEach([&]<typename Term>() {
    if (!std::is_same_v<Term, PressureTerm> && (terms & PairTermTypes::bit<Term>())) {
      names += (names.empty() ? "" : " + ") + std::string(Term::kName);
    }
  });
  const bool pressure = terms & PairTermTypes::bit<PressureTerm>();
  if (names.empty()) names = pressure ? "pressure only" : "nothing";
  if (!pressure) names += " (no pressure force)";
  const bool compiled = isCompiled(pair.kernel, terms, config.oneMass);
  // Listed, but compiled for one particle mass only, where the scene has several.
  const bool oneMassOnly = !compiled && isCompiled(pair.kernel, terms, true);
  return fmt::format("{} {}D over cluster pairs, {} {}{}", kernelName(pair.kernel), dimension,
                     compiled      ? "compiled for"
                     : oneMassOnly ? "generic loop (compiled for one particle mass only) for"
                                   : "generic loop (not compiled) for",
                     names, compiled && config.oneMass ? ", one particle mass" : "");
}

bool pairLoopWritesEnergy(const PairSphParams& pair, const PhysicsConfig& config, int dimension) {
  return PairTermTypes::writes(PairTermTypes::active({pair, config, dimension, 0.0})).energy;
}

void computePairForces(Particles& P, const NeighborRanges& ranges, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP,
                       PairArrays& arrays, PairLoopPath path, double* virial) {
  pairForces(P, nullptr, &ranges, pair, config, dimension, deltaP, arrays, path, virial);
}

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP,
                       PairArrays& arrays, PairLoopPath path, double* virial) {
  pairForces(P, &list, nullptr, pair, config, dimension, deltaP, arrays, path, virial);
}

void computePairForces(Particles& P, const NeighborList& list, const PairSphParams& pair,
                       const PhysicsConfig& config, int dimension, double deltaP) {
  PairArrays arrays;
  computePairForces(P, list, pair, config, dimension, deltaP, arrays);
}

void summationDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                      int dimension, std::uint32_t groupBit, bool quadricKernel,
                      const std::vector<std::uint8_t>& types) {
  if (quadricKernel) {
    if (dimension == 2) {
      kernelSumDensity<QuadricKernel<2>, false>(P, list, pair.h, groupBit, types);
    } else {
      kernelSumDensity<QuadricKernel<3>, false>(P, list, pair.h, groupBit, types);
    }
    return;
  }
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, false>(P, list, pair.h, groupBit, types);
  });
}

void shepardDensity(Particles& P, const NeighborList& list, const PairSphParams& pair,
                    int dimension, std::uint32_t groupBit) {
  withKernel(pair.kernel, dimension, pair.h, [&](const auto& kernel) {
    kernelSumDensity<std::decay_t<decltype(kernel)>, true>(P, list, pair.h, groupBit);
  });
}

}  // namespace sph
