#pragma once
#include <array>
#include <vector>

#include "core/capacity_bytes.h"
#include "particles/particles.h"

namespace sph {

// What the pair loop reads, one contiguous array of doubles per field and component for owned
// and ghost particles alike, packed once per force evaluation. Separate component arrays let
// the compiler vectorise the neighbour loop (one gather per field and lane), a 2D scene packs
// and reads no z, and the per-particle quantities P/ρ² and Monaghan's R are computed here once
// per particle instead of once per pair.
struct PairArrays {
  // What the loop reads: the arrays below, or the store's own where they would be copies.
  struct View {
    const double* x[3] = {nullptr, nullptr, nullptr};
    const double* v[3] = {nullptr, nullptr, nullptr};
    const double *rho = nullptr, *mass = nullptr, *pOverRho2 = nullptr, *tensileR = nullptr,
                 *soundSpeed = nullptr, *volume = nullptr, *e = nullptr;
    const double* halfL[6] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
    std::int64_t entries = 0;  // readable entries of each array, padding included
  };
  View view;
  std::array<std::vector<double>, 3> x, v;
  std::vector<double> rho, mass;
  std::vector<double> pOverRho2;   // P/ρ²
  std::vector<double> tensileR;    // Monaghan (2000) R = ε |P|/ρ² where P < 0, else 0
  std::vector<double> soundSpeed;  // c, for δ-SPH's c̄_ab
  std::vector<double> volume;      // m/ρ, for δ-SPH (a division per particle, not per pair)
  std::vector<double> e;           // specific internal energy, for heat conduction
  // Half the kernel gradient correction matrix L (symmetric; sph/gradient_correction.h), the
  // components xx, yy, xy, and in 3D zz, xz, yz: packed as ½ I (no correction), then set by
  // the pass that computes L where the scene has the correction.
  std::array<std::vector<double>, 6> halfL;
  // That pass's sums of M (the same components) and, with ghosts, L in particle order for
  // their refresh: kept here so that a run allocates them once.
  std::array<std::vector<double>, 6> moments;
  // Where the pair loop that applies Newton's third law sums each particle's f/m (per
  // dimension), dρ/dt and de/dt, in sorted order; sized by the loop for the fields it sums.
  std::array<std::vector<double>, 5> reactions;
  // The reactions a chunk's pairs with later chunks give those chunks' clusters, per export
  // slot (pair_loop::slotReactions), which they add once every chunk is done.
  std::vector<double> exports;
  // The bytes all of these hold (`info memory`).
  size_t memoryBytes() const {
    return capacityBytes(x) + capacityBytes(v) + capacityBytes(rho) + capacityBytes(mass) +
           capacityBytes(pOverRho2) + capacityBytes(tensileR) + capacityBytes(soundSpeed) +
           capacityBytes(volume) + capacityBytes(e) + capacityBytes(halfL) +
           capacityBytes(moments) + capacityBytes(reactions) + capacityBytes(exports);
  }

  struct Needs {
    bool velocity = false, tensile = false, soundSpeed = false, volume = false;  // volume: m/ρ
    bool internalEnergy = false;
    bool gradientCorrection = false;  // halfL, as ½ I
    double tensileEpsilon = 0.0;
    double pressureOffset = 0.0;  // added to every P/ρ² (LammpsPairExtras::pressureOffset)
  };
  // Fills every array the loop needs from `particles` (owned and ghosts; ghosts refreshed):
  // entry k from particle (*order)[k], or k without an order. After the particles come
  // `padding` entries of a massless particle far away, so that a loop may read whole vectors
  // past the last particle. Without an order and padding, `view` points at the store's x, v,
  // ρ, m, c and e instead of copies (valid until the store changes).
  void pack(const Particles& particles, int dimension, const Needs& needs,
            const std::vector<std::uint32_t>* order = nullptr, size_t padding = 0);
};

}  // namespace sph
