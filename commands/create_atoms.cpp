// create_atoms TYPE box | region REGION | single X Y Z | random N SEED REGION|NULL
//              [units box|lattice]
#include "domain/create_atoms.h"

#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/communicator.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "parallel/new_particles.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
// "1e9" for the default limit, else the number.
std::string limitText(double limit) {
  return limit >= 1e9 ? "1e9" : fmt::format("{}", static_cast<std::int64_t>(limit));
}

// The `units box|lattice` keyword after the style's words; returns whether lattice units.
bool unitsKeyword(const Args& args, size_t first, size_t& unitsWord) {
  bool lattice = true;
  unitsWord = 0;
  for (size_t i = first; i < args.size(); i += 2) {
    args.choice(i, {"units"}, "units");
    lattice = args.choice(i + 1, {"box", "lattice"}, "box or lattice after units") == 1;
    unitsWord = i + 1;
  }
  return lattice;
}

void create(Session& session, const Args& args);

// A signal stops the point generation; nothing has been added to the store by then.
void run(Session& session, const Args& args) {
  try {
    create(session, args);
  } catch (const RunError& e) {
    throw RunError(fmt::format("create_atoms: {}; no particles were created", e.what()));
  }
}

void create(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "TYPE box|region REGION|single X Y Z|random N SEED REGION");
  requireBox(session, args);
  System& s = session.system();
  const std::int64_t type = args.positiveInteger(1, fmt::format("TYPE, from 1 to {}", s.ntypes));
  if (type > s.ntypes) args.fail(1, fmt::format("TYPE, from 1 to {}", s.ntypes));
  const size_t style =
      args.choice(2, {"box", "region", "single", "random"}, "box, region, single or random");
  const auto needLattice = [&] {
    if (!s.lattice)
      args.failWith(2,
                    "expected a lattice for this style: define one with the "
                    "lattice command first");
  };
  // Refuses a request that would run for ages (a tiny spacing in a big box).
  const auto checkSize = [&](const Region* region) {
    const double n = latticeCandidates(*s.lattice, region, s.box, s.dimension);
    if (n > session.limits.maxParticles) {
      args.failWith(2, fmt::format("expected at most {} lattice points to look at, got {:.3g} "
                                   "(is the lattice spacing right?)",
                                   limitText(session.limits.maxParticles), n));
    }
  };
  const Communicator& comm = world();
  // The memory the new particles take, asked before anything is allocated: each point while
  // the list of them is made (Vec3, every MPI rank makes every point) and its place in the
  // store. `pointCopies` is 2 where the list grows by doubling (an unknown count).
  const auto checkMemory = [&](double count, double pointCopies) {
    const double bytes = count * (pointCopies * sizeof(Vec3) * comm.size() +
                                  static_cast<double>(Particles::bytesPerParticle(s.dimension)));
    return memoryRefusal(bytes, fmt::format("{:.0f} particles need", count));
  };
  // A lattice is judged by its candidates first (for the whole box they are its points and a
  // few cells more); only when a region's would not fit are the points inside it counted,
  // which takes time but no memory.
  const auto checkLatticeMemory = [&](const Region* region) {
    const auto why = checkMemory(latticeCandidates(*s.lattice, region, s.box, s.dimension), 2.0);
    if (!why) return;
    if (!region) args.failWith(2, *why);
    const double count =
        static_cast<double>(latticePointCount(*s.lattice, region, s.box, s.dimension));
    if (const auto exact = checkMemory(count, 2.0)) args.failWith(2, *exact);
  };
  size_t unitsWord = 0;
  std::vector<Vec3> points;
  switch (style) {
    case 0:  // box
      unitsKeyword(args, 3, unitsWord);
      needLattice();
      checkSize(nullptr);
      checkLatticeMemory(nullptr);
      points = latticePoints(*s.lattice, nullptr, s.box, s.dimension);
      break;
    case 1: {  // region REGION
      const RegionPtr region = findRegion(session, args, 3);
      unitsKeyword(args, 4, unitsWord);
      needLattice();
      checkSize(region.get());
      checkLatticeMemory(region.get());
      points = latticePoints(*s.lattice, region.get(), s.box, s.dimension);
      break;
    }
    case 2: {  // single X Y Z
      const Vec3 x(args.real(3, "X (a number)"), args.real(4, "Y (a number)"),
                   args.real(5, "Z (a number)"));
      const bool lattice = unitsKeyword(args, 6, unitsWord);
      const Vec3 position = x.cwiseProduct(unitScale(session, args, lattice, unitsWord));
      const auto p = singlePoint(position, s.box, s.dimension);
      if (!p) {
        args.failWith(3, fmt::format("expected a point inside the box{}, got ({}, {}, {}) m",
                                     s.dimension == 2 ? " with z = 0" : "", position.x(),
                                     position.y(), position.z()));
      }
      points = {*p};
      break;
    }
    case 3: {  // random N SEED REGION|NULL
      const std::string what = fmt::format("N, the number of particles (1 to {})",
                                           limitText(session.limits.maxParticles));
      const std::int64_t n = args.positiveInteger(3, what);
      if (static_cast<double>(n) > session.limits.maxParticles) args.fail(3, what);
      const std::int64_t seed = args.positiveInteger(4, "SEED, a positive integer");
      RegionPtr region;
      if (args.word(5, "a region ID or NULL") != "NULL") region = findRegion(session, args, 5);
      unitsKeyword(args, 6, unitsWord);
      if (const auto why = checkMemory(static_cast<double>(n), 1.0)) args.failWith(3, *why);
      points = randomPoints(static_cast<size_t>(n), static_cast<std::uint64_t>(seed), region.get(),
                            s.box, s.dimension);
      if (points.size() < static_cast<size_t>(n)) {
        args.failWith(5, fmt::format("could place only {} of {} random particles in '{}' inside "
                                     "the box",
                                     points.size(), n, args[5]));
      }
      break;
    }
  }
  Particles& P = s.particles;
  const std::int64_t before = comm.sum(static_cast<std::int64_t>(P.owned()));
  const double total = static_cast<double>(before) + static_cast<double>(points.size());
  if (total > session.limits.maxParticles) {
    args.failWith(0, fmt::format("expected at most {} particles in all, got {} more for {:.0f}",
                                 limitText(session.limits.maxParticles), points.size(), total));
  }
  addNewParticles(P, points, static_cast<int>(type), s.typeMass[static_cast<size_t>(type)],
                  s.decomposition, s.box, comm);
  session.log().message(fmt::format("Created {} atoms", points.size()));
}
}  // namespace

Entry createAtomsEntry() {
  return {EntryKind::Command,
          "create_atoms",
          "fill a region with particles",
          "create_atoms TYPE box | region REGION | single X Y Z | random N SEED REGION|NULL "
          "[units box|lattice]",
          R"help(Creates particles of type TYPE (1..NTYPES), numbered on from the largest id.

Styles:
  box             a particle at every lattice point in the box
  region REGION   a particle at every lattice point in REGION and in the box
  single X Y Z    one particle at (X, Y, Z), which must be inside the box (z = 0 in 2D)
  random N SEED REGION
                  N particles at random positions in REGION (NULL: the whole box) and the
                  box; the same SEED (a positive integer) gives the same positions anywhere
Keyword:
  units lattice|box
                  for single: X Y Z in lattice units (the default, as in LAMMPS; times the
                  unit cell) or in metres
box and region need the lattice command first; in 2D only the z = 0 plane is filled. A
point belongs to the box when lo <= x < hi along each axis, so a periodic box is never
filled twice at its faces. New particles get the type's mass (0 until mass or set ...
mass sets it), zero velocity, and density rho = 0 and energy e = 0 until set ... density
(or a density fix) sets them.

Examples:
  create_atoms 1 box
  create_atoms 1 region water
  create_atoms 2 single 0.005 0.005 0 units box
  create_atoms 1 random 100 4711 drop)help",
          run};
}

}  // namespace sph::commands
