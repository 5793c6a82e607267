// create_box NTYPES REGION
#include <fmt/format.h>

#include <cmath>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "domain/region_block.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 2, 2, "NTYPES REGION");
  System& s = session.system();
  if (s.box.defined) args.failWith(0, "the box exists already (use clear to start again)");
  const std::int64_t ntypes =
      args.positiveInteger(1, "NTYPES, the number of particle types (>= 1)");
  if (ntypes > 1000) args.fail(1, "NTYPES, the number of particle types (1 to 1000)");
  const RegionPtr region = findRegion(session, args, 2);
  const auto* block = dynamic_cast<const BlockRegion*>(region.get());
  if (!block) {
    args.failWith(2, fmt::format("expected a block region (boxes are axis-aligned), got the {} "
                                 "region '{}'",
                                 region->style(), args[2]));
  }
  const BlockParams& p = block->params();
  if (!p.sideIn)
    args.failWith(2, fmt::format("expected a side in block, got '{}' (side out)", args[2]));
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(p.lo[d]) || !std::isfinite(p.hi[d]) || !(p.lo[d] < p.hi[d])) {
      args.failWith(
          2, fmt::format("expected a block with finite bounds and XLO < XHI, YLO < YHI, "
                         "ZLO < ZHI, got '{}' from ({} {} {}) to ({} {} {})",
                         args[2], p.lo.x(), p.lo.y(), p.lo.z(), p.hi.x(), p.hi.y(), p.hi.z()));
    }
  }
  // The particles of a 2D scene lie in the plane z = 0, which the box [ZLO, ZHI) must hold.
  if (s.dimension == 2 && !(p.lo.z() <= 0.0 && p.hi.z() > 0.0)) {
    args.failWith(2, fmt::format("expected z bounds that hold z = 0 in 2D (ZLO <= 0 < ZHI), got "
                                 "{} {}",
                                 p.lo.z(), p.hi.z()));
  }
  s.box.lo = p.lo;
  s.box.hi = p.hi;
  // A shrink-wrapped face starts 1e-4 of the box length further out, as in LAMMPS (its
  // Domain::set_initial_box), so that create_atoms fills lattice points on the face itself;
  // a run then wraps the box round the particles.
  for (int d = 0; d < s.dimension; ++d) {
    if (s.box.boundary[d] != BoundaryKind::Shrink) continue;
    const double margin = 1e-4 * (p.hi[d] - p.lo[d]);
    s.box.lo[d] -= margin, s.box.hi[d] += margin;
  }
  s.box.defined = true;
  s.decompose();
  s.ntypes = static_cast<int>(ntypes);
  s.typeMass.assign(static_cast<size_t>(ntypes) + 1, 0.0);
  session.log().message(
      fmt::format("Created orthogonal box = ({:.10g} {:.10g} {:.10g}) to ({:.10g} {:.10g} {:.10g})",
                  p.lo.x(), p.lo.y(), p.lo.z(), p.hi.x(), p.hi.y(), p.hi.z()));
}
}  // namespace

Entry createBoxEntry() {
  return {EntryKind::Command,
          "create_box",
          "create the simulation box",
          "create_box NTYPES REGION",
          R"help(Creates the simulation box: the block REGION (finite, side in), with NTYPES
particle types (1 to 1000). The boundary command decides what each face does. In 2D the
block's z bounds must hold z = 0 (ZLO <= 0 < ZHI, e.g. -0.5 0.5 in lattice units, or 0 0.1
as LAMMPS allows). Only one box: clear removes it. Per-type masses start unset (mass or
set ... mass).

Example:
  region box block 0 40 0 20 -0.5 0.5
  create_box 2 box)help",
          run};
}

}  // namespace sph::commands
