#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "domain/box.h"
#include "domain/lattice.h"
#include "domain/region.h"

namespace sph {

// Where create_atoms puts particles. A point belongs to the box when it is in [lo, hi) along
// each axis (Box::inside), so a periodic box is never filled twice at its faces; in 2D only
// x and y are checked and every point has z = 0.

// The lattice points inside `region` (nullptr: the whole box) and inside the box, in LAMMPS's
// order: z cells, then y, then x, then the basis points of each cell. Only the cells covering
// the region's bounds clipped to the box are visited; in 2D only the z = 0 plane. Both this and
// randomPoints throw RunError "interrupted (...)" when a signal asks to stop (SIGINT, SIGTERM).
std::vector<Vec3> latticePoints(const Lattice& lattice, const Region* region, const Box& box,
                                int dimension);

// How many points latticePoints() gives, without storing them (for a memory estimate).
std::size_t latticePointCount(const Lattice& lattice, const Region* region, const Box& box,
                              int dimension);

// How many lattice points latticePoints() would look at (cells visited times basis points),
// as a double so that a runaway request (a tiny spacing in a big box) can be refused first.
double latticeCandidates(const Lattice& lattice, const Region* region, const Box& box,
                         int dimension);

// The single point x if it is inside the box (z must be 0 in 2D), else nullopt.
std::optional<Vec3> singlePoint(const Vec3& x, const Box& box, int dimension);

// Up to n random points inside `region` (nullptr: the box) and the box: uniform in the
// region's bounds clipped to the box, keeping those the region contains (rejection). The
// same seed gives the same points on every platform: std::mt19937_64 with the seed, turned
// into doubles by its top 53 bits. Gives up after 1000 n + 10000 tries, so fewer than n points
// come back when the region is (nearly) empty.
std::vector<Vec3> randomPoints(std::size_t n, std::uint64_t seed, const Region* region,
                               const Box& box, int dimension);

}  // namespace sph
