// lattice STYLE SPACING [origin X Y Z]
#include <fmt/format.h>

#include <cmath>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
Lattice parse(const Args& args, int dimension, bool reducedDensity) {
  Lattice lattice;
  const size_t style = args.choice(1, {"sq", "sq2", "hex", "sc", "bcc", "fcc"},
                                   "a lattice style (sq, sq2, hex, sc, bcc or fcc)");
  static const LatticeStyle styles[] = {LatticeStyle::Sq, LatticeStyle::Sq2, LatticeStyle::Hex,
                                        LatticeStyle::Sc, LatticeStyle::Bcc, LatticeStyle::Fcc};
  lattice.style = styles[style];
  if (lattice.dimension() != dimension) {
    args.fail(1, dimension == 2 ? "a 2D lattice style (sq, sq2 or hex) for dimension 2"
                                : "a 3D lattice style (sc, bcc or fcc) for dimension 3");
  }
  if (reducedDensity) {
    // LAMMPS's lj units: the number is the reduced density rho* (points per unit volume), and
    // the lattice constant follows from the cell's points and shape.
    const double density =
        args.positiveReal(2, "RHO*, the reduced density of points under units lj (> 0)");
    lattice.spacing = 1.0;
    const Vec3 unit = lattice.cellSize();
    const double volume = unit.x() * unit.y() * (dimension == 3 ? unit.z() : 1.0);
    const double points = static_cast<double>(lattice.basis().size());
    lattice.spacing = std::pow(points / (density * volume), 1.0 / dimension);
  } else {
    lattice.spacing = args.positiveReal(2, "SPACING, the lattice constant in m (> 0)");
  }
  for (size_t i = 3; i < args.size();) {
    args.choice(i, {"origin"}, "origin");
    static const char* const what[] = {"X after origin, a fraction in [0, 1)",
                                       "Y after origin, a fraction in [0, 1)",
                                       "Z after origin, a fraction in [0, 1)"};
    for (int d = 0; d < 3; ++d) {
      const double f = args.real(i + 1 + d, what[d]);
      if (f < 0.0 || f >= 1.0) args.fail(i + 1 + d, what[d]);
      if (d == 2 && dimension == 2 && f != 0.0) args.fail(i + 3, "Z after origin = 0 in 2D");
      lattice.origin[d] = f;
    }
    i += 4;
  }
  return lattice;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "STYLE SPACING [origin X Y Z]");
  System& s = session.system();
  const bool reduced = s.units == "lj";
  const Lattice lattice = parse(args, s.dimension, reduced);
  s.lattice = lattice;
  const Vec3 cell = lattice.cellSize();
  if (reduced) {
    session.log().note(
        fmt::format("lattice: under units lj {} is the reduced density, as in "
                    "LAMMPS: the lattice constant is {}",
                    args[2], lattice.spacing));
  }
  session.log().message(fmt::format("Lattice spacing in x,y,z = {} {} {} (nearest {})", cell.x(),
                                    cell.y(), cell.z(), lattice.nearestSpacing()));
}
}  // namespace

Entry latticeEntry() {
  return {EntryKind::Command,
          "lattice",
          "the lattice for create_atoms and lattice units",
          "lattice sq|sq2|hex|sc|bcc|fcc SPACING [origin X Y Z]",
          R"help(Defines the lattice create_atoms fills regions with; its unit cell is also the
lattice unit of region, create_atoms single and velocity (units lattice).

Styles (SPACING = the lattice constant a in m; unit cell; nearest spacing):
  sq    2D, 1 point per cell, a x a, nearest a
  sq2   2D, 2 points (0,0) (1/2,1/2), a x a, nearest a/sqrt(2)
  hex   2D, 2 points (0,0) (1/2,1/2), a x a sqrt(3), nearest a (hexagonal)
  sc    3D, 1 point, a^3, nearest a
  bcc   3D, 2 points, a^3, nearest a sqrt(3)/2
  fcc   3D, 4 points, a^3, nearest a/sqrt(2)
2D styles need dimension 2, 3D styles dimension 3. Under units lj the number is LAMMPS's
reduced density rho* instead (points per unit area or volume), and a = (n/(rho* c))^(1/d) for
the n points of a cell of c a^d (a NOTE gives a). The nearest spacing is what
pair_style sph's tensCorr uses as DELTAP by default, and what set ... mass auto sums over.

Keywords:
  origin X Y Z   shifts the basis by these fractions of the unit cell, each in [0, 1)
                 (Z = 0 in 2D); default 0 0 0

Examples:
  lattice sq 0.001
  lattice fcc 0.002 origin 0.5 0.5 0.5)help",
          run};
}

}  // namespace sph::commands
