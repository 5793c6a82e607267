// processors PX PY PZ
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/communicator.h"
#include "core/error.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 3, 3, "PX PY PZ (each a positive integer or *)");
  System& s = session.system();
  ProcessorRequest request;
  for (int d = 0; d < 3; ++d) {
    const size_t i = static_cast<size_t>(d) + 1;
    if (args[i] == "*") continue;
    request.grid[static_cast<size_t>(d)] = static_cast<int>(
        args.positiveInteger(i, fmt::format("P{}, a positive integer or *", "XYZ"[d])));
  }
  if (s.box.defined) {
    args.failWith(0,
                  "the box exists already; processors must come before create_box or "
                  "read_data");
  }
  if (s.dimension == 2 && request.grid[2] > 1) {
    args.failWith(3, fmt::format("expected PZ 1 or * in a 2D scene, got {}", args[3]));
  }
  const int ranks = world().size();
  int fixed = 1;
  for (int d = 0; d < 3; ++d) fixed *= std::max(1, request.grid[static_cast<size_t>(d)]);
  if (ranks % fixed != 0) {
    args.failWith(0, fmt::format("expected a grid that can hold the {} MPI rank{} of this run, "
                                 "got {} x {} x {}",
                                 ranks, ranks == 1 ? "" : "s", args[1], args[2], args[3]));
  }
  try {
    Decomposition::chooseGrid(request, Vec3::Ones(), s.dimension, ranks);
  } catch (const InputError& e) {
    args.failWith(0, e.what() + std::string_view("processors: ").size());
  }
  s.processors = request;
}
}  // namespace

Entry processorsEntry() {
  return {EntryKind::Command,
          "processors",
          "the grid of MPI subdomains",
          "processors PX PY PZ",
          R"help(Sets how a run on several MPI ranks (mpirun -np N sph -in SCRIPT) cuts the box
into subdomains, one per rank: PX x PY x PZ of them along x, y and z, with PX PY PZ = N.
A * lets sph choose that count; by default (* * *) it picks the grid whose subdomains have
the least surface, so that the ranks exchange the fewest ghost particles. A 2D scene is one
subdomain deep in z. It must come before create_box or read_data, as in LAMMPS. On one rank
(no mpirun, or a build without MPI) the only grid is 1 x 1 x 1.

Each subdomain must be at least the neighbour cutoff (2h + skin) wide; run says which
direction to give fewer ranks where one is not.

Examples:
  processors * * *
  processors 4 1 1
  processors 2 * 1)help",
          run};
}

}  // namespace sph::commands
