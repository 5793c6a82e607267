// undump ID
#include <algorithm>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "ID");
  auto& dumps = session.system().dumps;
  const auto it =
      std::find_if(dumps.begin(), dumps.end(), [&](const auto& d) { return d->id() == args[1]; });
  if (it == dumps.end()) args.fail(1, "an existing dump ID");
  dumps.erase(it);
}
}  // namespace

Entry undumpEntry() {
  return {EntryKind::Command,
          "undump",
          "stop and remove a dump",
          "undump ID",
          R"help(Removes the dump ID: nothing more is written to its files (those written stay,
the .pvd collection of a vtu dump included).

Arguments:
  ID   a dump ID given to `dump`

As LAMMPS's undump.

Example:
  undump movie)help",
          run};
}

}  // namespace sph::commands
