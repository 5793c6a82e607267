// compute ID GROUP sph/integrity/atom
#include "output/compute_sph_integrity_atom.h"

#include "app/session.h"
#include "commands/commands.h"
#include "commands/particle_value_compute.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  addWordlessCompute<ComputeSphIntegrityAtom>(session, args);
}
}  // namespace

Entry computeSphIntegrityAtomEntry() {
  return {
      EntryKind::ComputeStyle,
      "sph/integrity/atom",
      "kernel sum sum_b V_b W_ab of every particle",
      "compute ID GROUP sph/integrity/atom",
      R"help(The kernel sum sum_b (m_b/rho_b) W_ab of each particle of GROUP (0 outside it) over the
particles b within the kernel support, itself included, with the kernel and H of the
current pair_style sph (which must be set when it is evaluated) and the minimum image
across periodic boundaries. It is 1 in the bulk of a well-resolved fluid, about 0.5 at a
flat free surface and lower at corners: a free-surface detector and a check that H
covers enough neighbours.

No arguments.

sph's own: LAMMPS's SPH package has no such compute.

Example:
  compute integ all sph/integrity/atom
  dump movie all vtu 100 out/f_*.vtu c_integ)help",
      run};
}

}  // namespace sph::commands
