// compute ID GROUP reduce sum|min|max|ave INPUT
#include "output/compute_reduce.h"

#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  // `compute` checked ID, GROUP and the style.
  args.expectCount(4, 2, 2, "MODE INPUT (one input)");
  ComputeReduceParams params;
  params.mode = static_cast<ReduceMode>(
      args.choice(4, {"sum", "min", "max", "ave"}, "a mode (sum, min, max or ave)"));
  params.input = parseDumpField(session, args, 5, false);
  System& system = session.system();
  system.computes.push_back(std::make_unique<ComputeReduce>(
      args[1], args[2], *system.groups.bit(args[2]), std::move(params)));
}
}  // namespace

Entry computeReduceEntry() {
  return {EntryKind::ComputeStyle,
          "reduce",
          "sum, min, max or average of a per-particle value",
          "compute ID GROUP reduce sum|min|max|ave INPUT",
          R"help(One number: the sum, minimum, maximum or average of INPUT over the particles
of GROUP, for thermo_style custom c_ID. An empty group gives 0.

Arguments:
  MODE    sum, min, max or ave
  INPUT   one per-particle value, one of
)help" + dumpFieldHelp(false) +
              R"help(.
          One input only: LAMMPS's several inputs make a vector, which thermo cannot print.

Examples:
  compute rmax all reduce max rho
  compute front fluid reduce max x
  compute integ all sph/integrity/atom
  compute imin all reduce min c_integ
  thermo_style custom step time rhomax c_rmax c_front c_imin)help",
          run};
}

}  // namespace sph::commands
