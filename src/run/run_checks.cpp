#include "run/run_checks.h"

#include <fmt/format.h>

#include <cmath>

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
// What one pass over the owned particles finds: the sum of every position, velocity, density
// (and energy) component, finite exactly when each is (short of an overflow of finite values,
// which the scan of reportNonFinite then reports as nothing), and how many particles lie
// outside a fixed face of the box (with `faces`).
struct ParticleScan {
  double sum = 0.0;
  std::int64_t outside = 0;
};

// All of it in one parallel region, since each region costs every thread a barrier.
ParticleScan scanParticles(const System& system, bool energy, bool faces) {
  const Particles& P = system.particles;
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
  double sum = 0.0;
  std::int64_t outside = 0;
#pragma omp parallel reduction(+ : sum, outside)
  {
    const IndexShare share = threadShare(n);
    for (int d = 0; d < P.dimension(); ++d) {
      const double* x = P.x.component(d).data();
      const double* v = P.v.component(d).data();
      if (faces && system.box.boundary[d] == BoundaryKind::Fixed) {
        const double lo = system.box.lo[d], hi = system.box.hi[d];
#pragma omp simd reduction(+ : sum, outside)
        for (std::int64_t i = share.begin; i < share.end; ++i) {
          sum += x[i] + v[i];
          outside += !(x[i] >= lo && x[i] < hi);
        }
      } else {
#pragma omp simd reduction(+ : sum)
        for (std::int64_t i = share.begin; i < share.end; ++i) sum += x[i] + v[i];
      }
    }
    const double* rho = P.rho.data();
#pragma omp simd reduction(+ : sum)
    for (std::int64_t i = share.begin; i < share.end; ++i) sum += rho[i];
    if (energy) {
      const double* e = P.e.data();
#pragma omp simd reduction(+ : sum)
      for (std::int64_t i = share.begin; i < share.end; ++i) sum += e[i];
    }
  }
  return {sum, outside};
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
  if (!std::isfinite(scanParticles(system, energy, false).sum)) reportNonFinite(system, energy);
}

bool checkMovedParticles(System& system, bool energy, const std::function<void()>& beforeRemoval) {
  const ParticleScan scan = scanParticles(system, energy, true);
  if (!std::isfinite(scan.sum)) reportNonFinite(system, energy);
  return scan.outside > 0 && removeOutside(system, beforeRemoval);
}

}  // namespace sph
