// write_dump GROUP vtu|custom FILE [FIELDS...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/run_agreement.h"
#include "output/dump_custom.h"
#include "output/dump_vtu.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 3, -1, "GROUP vtu|custom FILE [FIELDS...]");
  const System& system = session.system();
  const auto bit = system.groups.bit(args[1]);
  if (!bit) args.fail(1, "an existing group (see group)");
  const size_t style = args.choice(2, {"vtu", "custom"}, "a dump style (vtu or custom)");
  if (style == 0) {
    DumpVtu dump("write_dump", args[1], *bit, 1, parseDumpVtu(session, args, 3, false));
    dump.setLabel("write_dump");
    agreeOnFailure(world(), [&] { dump.write(system); });
  } else {
    DumpCustom dump("write_dump", args[1], *bit, 1, parseDumpCustom(session, args, 3));
    dump.setLabel("write_dump");
    agreeOnFailure(world(), [&] { dump.write(system); });
  }
}
}  // namespace

Entry writeDumpEntry() {
  return {EntryKind::Command,
          "write_dump",
          "write one particle snapshot now",
          "write_dump GROUP vtu|custom FILE [FIELDS...]",
          R"help(Writes the owned particles of GROUP once, now, as `dump ... vtu` or
`dump ... custom` would at this step (see `help dump vtu`, `help dump custom`); no
collection (.pvd, .vtu.series) is written.

Arguments:
  GROUP   an existing group
  vtu     FILE ends in .vtu; FIELDS are added to the default arrays id type mass velocity
          rho p
  custom  the LAMMPS text dump; FIELDS (at least one) are its columns
  FILE    a * in its name is replaced by the current step; missing folders are created

Examples:
  write_dump all vtu out/initial.vtu
  write_dump fluid custom out/final_*.txt id type x y vx vy rho p)help",
          run};
}

}  // namespace sph::commands
