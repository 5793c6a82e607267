#include "fixes/fix_nve_sph.h"

#include <algorithm>

#include "state/run_context.h"

namespace sph {

namespace {
// Both halves update every particle and keep the old values outside the group by a select
// (`member ? new : old`): a branch, or a store that may not happen, keeps the loops scalar.
// omp simd: the arrays are distinct, so no iteration depends on another. firstprivate pointer
// arrays: read from the shared ones, they are loaded again after every store (which might
// have changed them), and under the select's mask, which does not vectorise.

// Both passes go by blocks of kBlock particles and skip a block without a member of the group:
// the rebuild sorts the particles by place, so a wall's particles lie in a few runs, and the
// walls' pass (nve/sph/stationary) would otherwise read and write every fluid particle too.
constexpr std::int64_t kBlock = 64;

std::int64_t blockCount(std::int64_t n) {
  return (n + kBlock - 1) / kBlock;
}

// The particles [begin, end) of block b of n, or none where it holds no member of the group.
struct Block {
  std::int64_t begin, end;
};
Block memberBlock(const std::uint32_t* mask, std::uint32_t bit, std::int64_t b, std::int64_t n) {
  const std::int64_t i0 = b * kBlock, i1 = std::min(n, i0 + kBlock);
  std::uint32_t any = 0;
#pragma omp simd reduction(| : any)
  for (std::int64_t i = i0; i < i1; ++i) any |= mask[i];
  return (any & bit) != 0 ? Block{i0, i1} : Block{i0, i0};
}

// The first half of the step for the group's particles, in one pass over them: the kick-drift
// of the moving ones (per component: a 2D scene does no z work), and the half and full steps
// of ρ and e where the scene evolves them.
// `predict`: how far ρ and e are advanced for the forces (Δt, or ½Δt in LAMMPS's scheme).
template <int Dim, bool Move, bool Continuity, bool Energy>
void initialStep(Particles& P, double dt, double predict, std::uint32_t bit) {
  const auto x = P.x.pointers(), v = P.v.pointers(), f = P.f.pointers();
  const auto vHalf = P.vHalf.pointers();
  const double* mass = P.mass.data();
  const std::uint32_t* mask = P.groupMask.data();
  double *rho = P.rho.data(), *rhoHalf = P.rhoHalf.data(), *e = P.e.data(), *eHalf = P.eHalf.data();
  const double *drho = P.drho.data(), *de = P.de.data();
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static) firstprivate(x, v, f, vHalf)
  for (std::int64_t b = 0; b < blockCount(n); ++b) {
    const Block block = memberBlock(mask, bit, b, n);
#pragma omp simd
    for (std::int64_t i = block.begin; i < block.end; ++i) {
      const bool member = (mask[i] & bit) != 0;
      if constexpr (Move) {
        for (int d = 0; d < Dim; ++d) {
          const double xOld = x[d][i], vOld = v[d][i], halfOld = vHalf[d][i];
          const double a = f[d][i] / mass[i];
          const double half = vOld + 0.5 * dt * a;
          vHalf[d][i] = member ? half : halfOld;
          x[d][i] = member ? xOld + dt * half : xOld;
          v[d][i] = member ? vOld + dt * a : vOld;
        }
      }
      if constexpr (Continuity) {
        const double old = rho[i], halfOld = rhoHalf[i];
        rhoHalf[i] = member ? old + 0.5 * dt * drho[i] : halfOld;
        rho[i] = member ? old + predict * drho[i] : old;
      }
      if constexpr (Energy) {
        const double old = e[i], halfOld = eHalf[i];
        eHalf[i] = member ? old + 0.5 * dt * de[i] : halfOld;
        e[i] = member ? old + predict * de[i] : old;
      }
    }
  }
}

// The second half: the final kick and the final ρ and e.
template <int Dim, bool Move, bool Continuity, bool Energy>
void finalStep(Particles& P, double dt, std::uint32_t bit) {
  const auto v = P.v.pointers(), f = P.f.pointers(), vHalf = P.vHalf.pointers();
  const double* mass = P.mass.data();
  const std::uint32_t* mask = P.groupMask.data();
  double *rho = P.rho.data(), *e = P.e.data();
  const double *rhoHalf = P.rhoHalf.data(), *eHalf = P.eHalf.data(), *drho = P.drho.data(),
               *de = P.de.data();
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(static) firstprivate(v, f, vHalf)
  for (std::int64_t b = 0; b < blockCount(n); ++b) {
    const Block block = memberBlock(mask, bit, b, n);
#pragma omp simd
    for (std::int64_t i = block.begin; i < block.end; ++i) {
      const bool member = (mask[i] & bit) != 0;
      if constexpr (Move) {
        for (int d = 0; d < Dim; ++d) {
          const double kicked = vHalf[d][i] + 0.5 * dt * f[d][i] / mass[i], old = v[d][i];
          v[d][i] = member ? kicked : old;
        }
      }
      if constexpr (Continuity) {
        const double updated = rhoHalf[i] + 0.5 * dt * drho[i], old = rho[i];
        rho[i] = member ? updated : old;
      }
      if constexpr (Energy) {
        const double updated = eHalf[i] + 0.5 * dt * de[i], old = e[i];
        e[i] = member ? updated : old;
      }
    }
  }
}

// Calls f.template operator()<Dim, Move, Continuity, Energy>() for the run's case.
template <typename F>
void withCase(int dimension, bool move, bool continuity, bool energy, F&& f) {
  const auto energyCase = [&]<int Dim, bool Move, bool Continuity>() {
    if (energy) {
      f.template operator()<Dim, Move, Continuity, true>();
    } else {
      f.template operator()<Dim, Move, Continuity, false>();
    }
  };
  const auto continuityCase = [&]<int Dim, bool Move>() {
    if (continuity) {
      energyCase.template operator()<Dim, Move, true>();
    } else {
      energyCase.template operator()<Dim, Move, false>();
    }
  };
  const auto moveCase = [&]<int Dim>() {
    if (move) {
      continuityCase.template operator()<Dim, true>();
    } else {
      continuityCase.template operator()<Dim, false>();
    }
  };
  if (dimension == 2) {
    moveCase.template operator()<2>();
  } else {
    moveCase.template operator()<3>();
  }
}
}  // namespace

void FixNveSph::initialIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  const double dt = context.dt();
  const double predict = scheme_ == Scheme::Lammps ? 0.5 * dt : dt;
  const bool continuity = context.config.continuity, energy = context.config.evolveEnergy;
  if (stationary_ && !continuity && !energy) return;
  withCase(P.dimension(), !stationary_, continuity, energy,
           [&]<int Dim, bool Move, bool Continuity, bool Energy>() {
             initialStep<Dim, Move, Continuity, Energy>(P, dt, predict, groupBit());
           });
}

void FixNveSph::finalIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  const double dt = context.dt();
  const bool continuity = context.config.continuity, energy = context.config.evolveEnergy;
  if (stationary_ && !continuity && !energy) return;
  withCase(P.dimension(), !stationary_, continuity, energy,
           [&]<int Dim, bool Move, bool Continuity, bool Energy>() {
             finalStep<Dim, Move, Continuity, Energy>(P, dt, groupBit());
           });
}

}  // namespace sph
