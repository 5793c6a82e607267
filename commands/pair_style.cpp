// pair_style STYLE ARGS...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/style_lookup.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "a pair style and its arguments");
  const Entry& style = findStyle(session, args, EntryKind::PairStyle, 1);
  runStyle(session, args, style, 1);
}
}  // namespace

Entry pairStyleEntry() {
  return {EntryKind::Command,
          "pair_style",
          "choose the particle interaction",
          "pair_style STYLE ARGS...",
          R"help(Chooses how particles interact and with which parameters; `help pair_style STYLE`
explains a style's arguments. A new pair_style replaces the previous one. The pair style
`sph` is the SPH force and density engine.

LAMMPS's SPH styles (sph/taitwater, sph/taitwater/morris, sph/idealgas, sph/lj, sph/rhosum,
sph/heatconduction, alone or in hybrid/overlay) run with LAMMPS's pair_coeff words and
equations. `sph` is the style of earlier LIGGGHTS releases, with the same words; LIGGGHTS's
later sph/artVisc/tensCorr, whose artVisc takes no sound speed, is not read.

Example:
  pair_style sph wendland 0.001 artVisc 1e-4 0 1484. 1e-8)help",
          run};
}

}  // namespace sph::commands
