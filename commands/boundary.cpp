// boundary X Y Z
#include <fmt/format.h>

#include <array>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 3, 3, "X Y Z, each p, f or s");
  std::array<BoundaryKind, 3> kinds{};
  static const char* const axes[] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const size_t k =
        args.choice(1 + d, {"p", "f", "s"}, fmt::format("p, f or s for the {} boundary", axes[d]));
    kinds[d] = k == 0   ? BoundaryKind::Periodic
               : k == 1 ? BoundaryKind::Fixed
                        : BoundaryKind::Shrink;
  }
  System& s = session.system();
  if (s.box.defined) {
    args.failWith(0, "the box exists already; boundary must come before create_box or read_data");
  }
  if (s.dimension == 2 && kinds[2] != BoundaryKind::Periodic) args.fail(3, "p for z in 2D");
  s.box.boundary = kinds;
}
}  // namespace

Entry boundaryEntry() {
  return {EntryKind::Command,
          "boundary",
          "periodic, fixed or shrink-wrapped box faces",
          "boundary X Y Z",
          R"help(Sets the kind of boundary along x, y and z (default p p p), each one of
  p   periodic: a particle leaving on one side comes back on the other
  f   fixed: the face does not move; a particle leaving the box is lost (an error unless
      thermo_modify lost ignore)
  s   shrink-wrapped: the face follows the outermost particle, re-fitted with the neighbour
      list; create_box puts it 1e-4 of the box length outside its bound (as LAMMPS), so that
      create_atoms fills the lattice points on the bound itself
In 2D, z must be p. It must come before create_box or read_data. (LAMMPS's mixed forms such
as fs and m are not supported.)

Examples:
  boundary p p p
  boundary f f p)help",
          run};
}

}  // namespace sph::commands
