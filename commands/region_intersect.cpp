// region ID intersect N ID1 ID2 ... [side in|out]
#include "domain/region_intersect.h"

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  defineCombinedRegion<IntersectParams, IntersectRegion>(session, args);
}
}  // namespace

Entry regionIntersectEntry() {
  return {EntryKind::RegionStyle,
          "intersect",
          "the intersection of regions",
          "region ID intersect N ID1 ID2 ... [side in|out]",
          R"help(The points in every one of the N (>= 2) regions ID1 ID2 ..., each with its own
side. It holds the regions as they are now: redefining one later does not change it.
`units` is accepted and has no effect. For fix wall/region/sph its surfaces are the parts
of the members' surfaces inside all the other members.

As LAMMPS's region intersect; LAMMPS's move, rotate and open keywords are refused
with an error.

Example:
  region channel intersect 2 box notpost)help",
          run};
}

}  // namespace sph::commands
