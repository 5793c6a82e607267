// uncompute ID
#include <fmt/format.h>

#include <algorithm>

#include "app/session.h"
#include "commands/commands.h"
#include "output/compute_reduce.h"
#include "output/dump_custom.h"
#include "output/dump_vtu.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "ID");
  System& system = session.system();
  const std::string& id = args[1];
  auto& computes = system.computes;
  const auto it =
      std::find_if(computes.begin(), computes.end(), [&](const auto& c) { return c->id() == id; });
  if (it == computes.end()) args.fail(1, "an existing compute ID");
  // Refuse to leave a user of it dangling: LAMMPS would only fail at the next run.
  const auto& columns = system.thermo.columns;
  if (std::find(columns.begin(), columns.end(), "c_" + id) != columns.end()) {
    args.failWith(1, fmt::format("compute '{}' is used by thermo_style (c_{}); change "
                                 "thermo_style first",
                                 id, id));
  }
  for (const auto& dump : system.dumps) {
    const auto* vtu = dynamic_cast<const DumpVtu*>(dump.get());
    const auto* custom = dynamic_cast<const DumpCustom*>(dump.get());
    if ((vtu && vtu->usesCompute(id)) || (custom && custom->usesCompute(id))) {
      args.failWith(
          1, fmt::format("compute '{}' is used by dump '{}'; undump it first", id, dump->id()));
    }
  }
  for (const auto& other : computes) {
    const auto* reduce = dynamic_cast<const ComputeReduce*>(other.get());
    if (reduce && !reduce->params().input.field && reduce->params().input.computeId == id) {
      args.failWith(1, fmt::format("compute '{}' is used by compute '{}'; uncompute it first", id,
                                   other->id()));
    }
  }
  computes.erase(it);
}
}  // namespace

Entry uncomputeEntry() {
  return {EntryKind::Command,
          "uncompute",
          "remove a compute",
          "uncompute ID",
          R"help(Removes the compute ID. A compute still named by thermo_style, a dump or
another compute cannot be removed: change or remove that user first.

Arguments:
  ID   a compute ID given to `compute`

As LAMMPS's uncompute.

Example:
  uncompute rmax)help",
          run};
}

}  // namespace sph::commands
