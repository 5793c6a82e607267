// unfix ID
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "one fix ID");
  auto& fixes = session.system().fixes;
  for (auto it = fixes.begin(); it != fixes.end(); ++it) {
    if ((*it)->id() == args[1]) {
      fixes.erase(it);
      return;
    }
  }
  args.fail(1, "the ID of an existing fix");
}
}  // namespace

Entry unfixEntry() {
  return {EntryKind::Command,
          "unfix",
          "remove a fix",
          "unfix ID",
          R"help(Removes the fix with this ID; the others keep their order.

As LAMMPS's unfix.

Example:
  unfix gravity)help",
          run};
}

}  // namespace sph::commands
