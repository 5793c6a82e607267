// region ID union N ID1 ID2 ... [side in|out]
#include "domain/region_union.h"

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  defineCombinedRegion<UnionParams, UnionRegion>(session, args);
}
}  // namespace

Entry regionUnionEntry() {
  return {EntryKind::RegionStyle,
          "union",
          "the union of regions",
          "region ID union N ID1 ID2 ... [side in|out]",
          R"help(The points in any of the N (>= 2) regions ID1 ID2 ..., each with its own side.
The union holds the regions as they are now: redefining one later does not change it.
`units` is accepted and has no effect (the members have their own). For fix
wall/region/sph its surfaces are the members' surfaces not buried in another member.

As LAMMPS's region union; LAMMPS's move, rotate and open keywords are refused with
an error.

Example:
  region walls union 3 left right floor)help",
          run};
}

}  // namespace sph::commands
