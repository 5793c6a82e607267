// compute ID GROUP ke
#include "output/compute_ke.h"

#include "app/session.h"
#include "commands/commands.h"
#include "commands/particle_value_compute.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addWordlessCompute<ComputeKe>(session, args);
}
}  // namespace

Entry computeKeEntry() {
  return {EntryKind::ComputeStyle,
          "ke",
          "the kinetic energy of a group",
          "compute ID GROUP ke",
          R"help(The kinetic energy sum m v^2 / 2 of the particles of GROUP in J, one number, as
LAMMPS's compute ke: c_ID in thermo columns and expressions. It is extensive: thermo_modify
norm yes prints it per particle.

No arguments.

Example:
  compute kew water ke
  thermo_style custom step c_kew)help",
          run};
}

}  // namespace sph::commands
