#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "particles/halo_plan.h"
#include "particles/vector_field.h"

namespace sph {

// The particle store, structure of arrays: one contiguous array per field. Owned particles
// come first (indices 0..owned()-1), ghost particles (periodic images now, halo copies of
// other ranks later) after them. A ghost is a copy of owned particle ghostSource[g - owned()]
// shifted by ghostShift[g - owned()]. Vector fields hold as many components as the scene has
// dimensions (setDimension).
class Particles {
 public:
  // State (owned and ghosts).
  std::vector<std::int64_t> id;
  std::vector<int> type;                 // 1..ntypes
  std::vector<std::uint32_t> groupMask;  // bit g set: member of group g (bit 0: all)
  VectorField x, v;
  std::vector<double> mass, rho, e;  // e: specific internal energy (J/kg)
  // Heat capacity per unit mass (LAMMPS's atom_style sph cv), T = e/cv; 1 unless set. Only
  // the Lennard-Jones equation of state and compute sph/t/atom read it.
  std::vector<double> cv;
  // Image counts (LAMMPS's ix iy iz): how many times a particle has been wrapped through each
  // periodic direction, + for the upper face, so that x + image L is its unwrapped position.
  std::array<std::vector<std::int32_t>, 3> image;
  // Derived each step.
  VectorField f;                   // force (N), owned only meaningful
  std::vector<double> p;           // pressure from the equation of state
  std::vector<double> drho, de;    // time derivatives of rho and e (owned)
  std::vector<double> soundSpeed;  // c from the equation of state
  // Integrator scratch: the half-step state of the kick-drift-kick scheme (owned).
  VectorField vHalf;
  std::vector<double> rhoHalf, eHalf;
  // Ghost bookkeeping: in a serial run one entry per ghost; in a decomposed run (more than
  // one MPI rank) the halo's swaps instead, and no entries.
  std::vector<std::uint32_t> ghostSource;
  std::vector<Vec3> ghostShift;
  HaloPlan halo;

  int dimension() const { return x.dimension(); }
  // 2 or 3. From 3 to 2 only where every z (of x, v, f, vHalf) is 0: a logic error otherwise.
  void setDimension(int dimension);

  size_t owned() const { return owned_; }
  size_t size() const { return id.size(); }
  size_t ghosts() const { return id.size() - owned_; }

  // Appends an owned particle (only while there are no ghosts); returns its index. Velocity,
  // force, pressure and energy start at zero.
  size_t addOwned(std::int64_t id, int type, const Vec3& position, double mass, double rho);
  // Gives particle i, appended by appendOwned (every field zero), what addOwned gives a new
  // particle: many particles at once are appended together and then set, rather than each
  // resizing every field.
  void setAppended(size_t i, std::int64_t id, int type, const Vec3& position, double mass,
                   double rho);
  // Room for n particles in every field, so that adding them one by one does not leave up to
  // twice the memory in capacity and freed copies (create_atoms knows its count up front).
  void reserve(size_t n);
  // Removes the owned particles with remove[i] true, keeping the order of the others.
  void removeOwned(const std::vector<bool>& remove);
  // Reorders owned particles: new index k holds old particle order[k] (a permutation).
  void permuteOwned(const std::vector<std::uint32_t>& order);
  // Drops all ghosts, then appends copies of owned particles shifted by `shift`.
  void clearGhosts();
  void addGhost(std::uint32_t source, const Vec3& shift);
  // Appends n ghosts, every field zero, for the halo exchange to fill.
  void addGhosts(size_t n);
  // Copies the state of each periodic image's source into it (positions shifted). A
  // decomposed run's halo is refreshed by refreshGhosts (parallel/domain_exchange.h) instead.
  void refreshPeriodicGhosts();
  // Bytes the store holds per particle in `dimension` (every field, no ghost bookkeeping): what
  // commands that create particles estimate their memory from.
  static size_t bytesPerParticle(int dimension);
  // The largest id in use (0 when empty).
  std::int64_t maxId() const;
  void clear();
  // Makes the store n owned particles and no ghosts, every field resized (new entries
  // zero): for readers (restart files) that then fill every field.
  void resizeOwned(size_t n);
  // Drops the ghosts and appends n owned particles, every field zero (for migration to fill).
  void appendOwned(size_t n);

  // Calls f(array) for every per-particle array (each component of a vector field is one),
  // owned and ghosts, ghost bookkeeping excepted, so that no field is forgotten (reordering,
  // ghost copies, restart files).
  template <typename F>
  void forEachField(F&& f) {
    f(id), f(type), f(groupMask);
    x.forEachComponent(f), v.forEachComponent(f);
    f(mass), f(rho), f(e), f(cv);
    f(image[0]), f(image[1]), f(image[2]);
    this->f.forEachComponent(f);
    f(p), f(drho), f(de), f(soundSpeed);
    vHalf.forEachComponent(f);
    f(rhoHalf), f(eHalf);
  }
  template <typename F>
  void forEachField(F&& f) const {
    const_cast<Particles&>(*this).forEachField([&f](const auto& field) { f(field); });
  }
  // f(name, bytes) for each field of forEachField (a vector field's components together),
  // the bytes it holds (capacity): the memory report (`info memory`). A test checks that the
  // two lists hold the same bytes.
  template <typename F>
  void forEachFieldBytes(F&& f) const {
    f("id", capacityBytes(id)), f("type", capacityBytes(type));
    f("groupMask", capacityBytes(groupMask)), f("x", x.capacityBytes()), f("v", v.capacityBytes());
    f("mass", capacityBytes(mass)), f("rho", capacityBytes(rho)), f("e", capacityBytes(e));
    f("cv", capacityBytes(cv)), f("image", capacityBytes(image)), f("f", this->f.capacityBytes());
    f("p", capacityBytes(p)), f("drho", capacityBytes(drho)), f("de", capacityBytes(de));
    f("c", capacityBytes(soundSpeed)), f("vHalf", vHalf.capacityBytes());
    f("rhoHalf", capacityBytes(rhoHalf)), f("eHalf", capacityBytes(eHalf));
  }

 private:
  void resizeAll(size_t n);
  size_t owned_ = 0;
};

}  // namespace sph
