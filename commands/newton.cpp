// newton on|off [on|off]
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 2, "on|off [on|off] (pair, then bond)");
  for (size_t i = 1; i < args.size(); ++i) args.choice(i, {"on", "off"}, "on or off");
  session.log().note(
      "newton: sph decides Newton's third law itself (its pair loop computes a pair once within "
      "a chunk of columns and from both sides across chunks); nothing changed");
}
}  // namespace

Entry newtonEntry() {
  return {EntryKind::Command,
          "newton",
          "LAMMPS's Newton's-third-law switch; accepted, changes nothing",
          "newton on|off [on|off]",
          R"help(Accepted so that LAMMPS and LIGGGHTS scripts run unchanged; it changes nothing
and prints one NOTE. In LAMMPS it says whether a pair between particles on two processors is
computed once (on) or on both (off). sph decides that itself: its pair loop computes each pair
once within a chunk of cell columns (Newton's third law) and from both sides across chunks, so
that the result is the same on any number of threads. The words are checked as LAMMPS checks
them: on or off, for pairs and then bonds.

Examples:
  newton on
  newton off off)help",
          run};
}

}  // namespace sph::commands
