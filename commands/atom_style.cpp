// atom_style sph
#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "sph");
  args.choice(1, {"sph"}, "sph (the only atom style)");
  System& s = session.system();
  if (s.box.defined) {
    args.failWith(0,
                  "the box exists already; atom_style must come before create_box or "
                  "read_data");
  }
  s.atomStyleSet = true;
}
}  // namespace

Entry atomStyleEntry() {
  return {EntryKind::Command,
          "atom_style",
          "what a particle carries (sph)",
          "atom_style sph",
          R"help(Chooses what each particle carries. The one style, sph, is what every scene uses
anyway: id, type, mass, position, velocity, density rho, pressure p and specific internal
energy e (used when the equation of state needs it). It must come before create_box or
read_data; read_data and write_data use LAMMPS's atom_style sph columns.

Example:
  atom_style sph)help",
          run};
}

}  // namespace sph::commands
