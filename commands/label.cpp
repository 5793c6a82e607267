// label ID
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session&, const Args& args) {
  args.expectCount(1, 1, 1, "one label name");
}
}  // namespace

Entry labelEntry() {
  return {
      EntryKind::Command,
      "label",
      "mark a place in a script for jump",
      "label ID",
      R"help(Marks a line that `jump FILE ID` or `jump SELF ID` continues from. Executing a label
does nothing.

As LAMMPS's label.

Example (a loop over three values):
  variable a index 1 2 3
  label loop
  print "a = $a"
  next a
  jump SELF loop)help",
      run};
}

}  // namespace sph::commands
