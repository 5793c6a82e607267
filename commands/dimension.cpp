// dimension 2|3
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "2 or 3");
  const int dimension = args.choice(1, {"2", "3"}, "2 or 3") == 0 ? 2 : 3;
  System& s = session.system();
  if (s.box.defined) {
    args.failWith(0, "the box exists already; dimension must come before create_box or read_data");
  }
  if (dimension == 2 && !s.box.periodic(2)) {
    args.failWith(1, fmt::format("a 2D scene needs a periodic z boundary, but boundary z is '{}'; "
                                 "use boundary X Y p first",
                                 s.box.boundary[2] == BoundaryKind::Fixed ? "f" : "s"));
  }
  if (s.lattice && s.lattice->dimension() != dimension) {
    args.failWith(1, fmt::format("the lattice defined is {}D; define the lattice after dimension",
                                 s.lattice->dimension()));
  }
  s.setDimension(dimension);
}
}  // namespace

Entry dimensionEntry() {
  return {EntryKind::Command,
          "dimension",
          "2D or 3D scene",
          "dimension 2|3",
          R"help(Sets the dimension of the scene (default 3). A 2D scene lives in the x-y plane with
z = 0: lattices sq, sq2 and hex, kernels with the 2D normalisation, and a periodic z boundary.
It must come before create_box or read_data, and before the lattice command.

As LAMMPS's dimension (default 3, before the box is made).

Example:
  dimension 2)help",
          run};
}

}  // namespace sph::commands
