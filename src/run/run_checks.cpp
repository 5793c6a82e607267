#include "run/run_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/communicator.h"
#include "core/error.h"
#include "core/thread_share.h"

namespace sph {

double resolveDeltaP(const System& system) {
  const PairSphParams& pair = *system.pair;
  if (!pair.tensCorr) return 0.0;
  if (pair.tensCorr->deltaP) return *pair.tensCorr->deltaP;
  return system.lattice->nearestSpacing();
}

double listCutoff(const System& system) {
  const double support = 2.0 * system.pair->h;
  return support + system.neighbor.skin.value_or(0.1 * support);
}

void checkReadyToRun(const System& system, const PhysicsConfig& config) {
  const auto fail = [](const std::string& message) { throw InputError("run: " + message, 0); };
  if (!system.box.defined) fail("no simulation box yet; use create_box or read_data first");
  if (world().sum(static_cast<std::int64_t>(system.particles.owned())) == 0)
    fail("no particles; use create_atoms or read_data first");
  if (!system.pair) fail("no pair style; use pair_style sph ... first");
  if (system.interacts.empty()) fail("no pair coefficients; use pair_coeff * * after pair_style");
  for (const auto& part : system.pairParts) {
    if (!part.coefficients) {
      fail(fmt::format("pair_style {} has no pair_coeff for {} yet (help pair_style {})",
                       system.pairStyle, part.name, part.name));
    }
  }
  const PairSphParams& pair = *system.pair;
  if (pair.lammps && pair.lammps->summationEvery) {
    if (const auto missing = pair.lammps->summationPairs.missingWithin()) {
      fail(
          fmt::format("sph sums sph/rhosum's density over every pair within the types its "
                      "pair_coeff names ({}), but none names {} {}: add pair_coeff {} {} "
                      "sph/rhosum",
                      pair.lammps->summationPairs.describe(), missing->first, missing->second,
                      missing->first, missing->second));
    }
  }
  if (pair.tensCorr && !pair.tensCorr->deltaP && !system.lattice) {
    fail("tensCorr needs DELTAP (pair_style sph ... tensCorr EPSILON DELTAP) or a lattice");
  }
  if (config.diffusionDelta && !config.continuity) {
    fail("fix sph/density/diffusion needs fix sph/density/continuity (it adds to drho/dt)");
  }
  if (config.diffusionDelta && config.diffusionHydrostatic && config.gravityFixes != 1) {
    fail(fmt::format(
        "fix sph/density/diffusion hydrostatic yes takes g from the one fix gravity, but there "
        "{}",
        config.gravityFixes == 0 ? "is none" : fmt::format("are {}", config.gravityFixes)));
  }
  const Particles& P = system.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(P.mass[i] > 0.0)) {
      fail(fmt::format("particle {} has mass {}; set masses with mass or set ... mass", P.id[i],
                       P.mass[i]));
    }
    if (!(P.rho[i] > 0.0)) {
      fail(fmt::format("particle {} has density {}; set densities with set ... density", P.id[i],
                       P.rho[i]));
    }
  }
  const double cutoff = listCutoff(system);
  for (int d = 0; d < system.dimension; ++d) {
    // One rank makes every image a particle meets (periodic_ghosts.h); the halo exchange of
    // several ranks sends one.
    if (world().parallel() && system.box.periodic(d) && cutoff >= 0.5 * system.box.length()[d]) {
      fail(
          fmt::format("the periodic box is {} m in {}, less than twice the cutoff 2h + skin = {} "
                      "m, which needs one MPI rank",
                      system.box.length()[d], "xyz"[d], cutoff));
    }
  }
}

namespace {
// What one pass over the owned particles finds: the sum of every component it reads, finite
// exactly when each is (short of an overflow of finite values, which the scan of
// reportNonFinite then reports as nothing); after a move also how many particles lie outside
// a fixed face of the box and the largest squared move since the last neighbour build.
struct ParticleScan {
  double sum = 0.0;
  std::int64_t outside = 0;
  double largestMove2 = 0.0;
};

// All of it in one parallel region, since each region costs every thread a barrier. After a
// move: x, v, ρ (and e), the faces and the moves; at the end of a step only v, ρ (and e), since
// positions change only in the integrators' first half.
template <int Dim, bool AfterMove>
ParticleScan scanParticles(const System& system, bool energy) {
  const Particles& P = system.particles;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  const auto x = P.x.pointers(), v = P.v.pointers();
  const VectorField& atBuild = system.lastBuild.positions;
  // A build always precedes a move; a record of other particles (none yet) counts as moved.
  const bool moves = AfterMove && atBuild.size() == P.owned() && atBuild.dimension() == Dim;
  const auto b = atBuild.pointers();
  std::array<double, 3> lo{}, hi{};
  for (int d = 0; d < Dim; ++d) {
    const bool fixed = system.box.boundary[d] == BoundaryKind::Fixed;
    lo[d] = fixed ? system.box.lo[d] : -std::numeric_limits<double>::infinity();
    hi[d] = fixed ? system.box.hi[d] : std::numeric_limits<double>::infinity();
  }
  const double *x0 = x[0], *x1 = x[1], *x2 = x[2], *v0 = v[0], *v1 = v[1], *v2 = v[2];
  const double *b0 = moves ? b[0] : x0, *b1 = moves ? b[1] : x1, *b2 = moves ? b[2] : x2;
  const double* rho = P.rho.data();
  double sum = 0.0, largest = 0.0;
  std::int64_t outside = 0;
#pragma omp parallel reduction(+ : sum, outside) reduction(max : largest)
  {
    const IndexShare share = threadShare(n);
    if constexpr (AfterMove) {
#pragma omp simd reduction(+ : sum, outside) reduction(max : largest)
      for (std::int64_t i = share.begin; i < share.end; ++i) {
        const double d0 = x0[i] - b0[i], d1 = x1[i] - b1[i];
        double moved2 = d0 * d0 + d1 * d1;
        sum += x0[i] + v0[i] + x1[i] + v1[i] + rho[i];
        outside += !(x0[i] >= lo[0] && x0[i] < hi[0]) + !(x1[i] >= lo[1] && x1[i] < hi[1]);
        if constexpr (Dim == 3) {
          const double d2 = x2[i] - b2[i];
          moved2 += d2 * d2;
          sum += x2[i] + v2[i];
          outside += !(x2[i] >= lo[2] && x2[i] < hi[2]);
        }
        largest = std::max(largest, moved2);
      }
    } else {
#pragma omp simd reduction(+ : sum)
      for (std::int64_t i = share.begin; i < share.end; ++i) {
        sum += v0[i] + v1[i] + rho[i];
        if constexpr (Dim == 3) sum += v2[i];
      }
    }
    if (energy) {
      const double* e = P.e.data();
#pragma omp simd reduction(+ : sum)
      for (std::int64_t i = share.begin; i < share.end; ++i) sum += e[i];
    }
  }
  if (AfterMove && !moves) largest = std::numeric_limits<double>::infinity();
  return {sum, outside, largest};
}

template <bool AfterMove>
ParticleScan scanParticles(const System& system, bool energy) {
  return system.particles.dimension() == 3 ? scanParticles<3, AfterMove>(system, energy)
                                           : scanParticles<2, AfterMove>(system, energy);
}

// Only after the sum was not finite: the particle and the quantity.
void reportNonFinite(const System& system, bool energy) {
  const Particles& P = system.particles;
  const auto nonFinite = [&](size_t i, const char* what, const Vec3& value) {
    throw RunError(
        fmt::format("step {}: particle {} has a non-finite {} ({}, {}, {}); the run "
                    "is unstable: reduce the time step",
                    system.step, P.id[i], what, value.x(), value.y(), value.z()));
  };
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!P.x[i].allFinite()) nonFinite(i, "position", P.x[i]);
    if (!P.v[i].allFinite()) nonFinite(i, "velocity", P.v[i]);
    if (!std::isfinite(P.rho[i])) {
      throw RunError(
          fmt::format("step {}: particle {} has a non-finite density ({}); the run is "
                      "unstable: reduce the time step",
                      system.step, P.id[i], P.rho[i]));
    }
    if (energy && !std::isfinite(P.e[i])) {
      throw RunError(fmt::format("step {}: particle {} has a non-finite internal energy ({})",
                                 system.step, P.id[i], P.e[i]));
    }
  }
}

// Only after some particle was counted outside: the error, or the removal.
bool removeOutside(System& system, const std::function<void()>& beforeRemoval) {
  Particles& P = system.particles;
  std::vector<bool> lost;
  for (int d = 0; d < system.dimension; ++d) {
    if (system.box.boundary[d] != BoundaryKind::Fixed) continue;
    for (size_t i = 0; i < P.owned(); ++i) {
      const double x = P.x[i][d];
      if (x >= system.box.lo[d] && x < system.box.hi[d]) continue;
      if (!system.thermo.lostIgnore) {
        throw RunError(fmt::format(
            "step {}: particle {} left the box through the fixed {}{} boundary ({} = {} m, box "
            "{} .. {} m); use thermo_modify lost ignore to drop such particles",
            system.step, P.id[i], "xyz"[d], x < system.box.lo[d] ? "lo" : "hi", "xyz"[d], x,
            system.box.lo[d], system.box.hi[d]));
      }
      lost.resize(P.owned(), false);
      lost[i] = true;
    }
  }
  if (lost.empty()) return false;
  if (beforeRemoval) beforeRemoval();
  size_t count = 0;
  for (bool l : lost) count += l;
  P.removeOwned(lost);
  system.lostParticles += static_cast<std::int64_t>(count);
  return true;
}
}  // namespace

void checkFinite(const System& system, bool energy) {
  if (!std::isfinite(scanParticles<false>(system, energy).sum)) reportNonFinite(system, energy);
}

MoveCheck checkMovedParticles(System& system, bool energy,
                              const std::function<void()>& beforeRemoval) {
  const ParticleScan scan = scanParticles<true>(system, energy);
  if (!std::isfinite(scan.sum)) reportNonFinite(system, energy);
  const bool removed = scan.outside > 0 && removeOutside(system, beforeRemoval);
  return {removed, scan.largestMove2};
}

}  // namespace sph
