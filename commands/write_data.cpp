// write_data FILE [nocoeff]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/run_agreement.h"
#include "core/version.h"
#include "io/data_file.h"
#include "parallel/domain_exchange.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 2, "FILE [nocoeff]");
  if (args.size() == 3) args.choice(2, {"nocoeff"}, "nocoeff");
  requireBox(session, args);
  const System& s = session.system();
  const std::string title = fmt::format(
      "LAMMPS data file via write_data, sph {}, timestep = {}, units = {}, atom_style sph",
      kVersion, s.step, s.units);
  // On several ranks, rank 0 writes every rank's particles (in rank order).
  const Communicator& comm = world();
  const Particles gathered = comm.parallel() ? gatherParticles(s.particles, comm) : Particles();
  agreeOnFailure(comm, [&] {
    if (!comm.root()) return;
    try {
      writeDataFile(args[1], title, s.box, s.ntypes, s.typeMass,
                    comm.parallel() ? gathered : s.particles);
    } catch (const DataFileError& e) {
      args.failWith(1, e.what());
    }
  });
}
}  // namespace

Entry writeDataEntry() {
  return {EntryKind::Command,
          "write_data",
          "write the box and particles as a LAMMPS data file",
          "write_data FILE [nocoeff]",
          R"help(Writes the box, the types and the particles to FILE as a LAMMPS data file for
atom_style sph, which read_data (sph's or LAMMPS's) reads back:
  N atoms / T atom types / xlo xhi / ylo yhi / zlo zhi
  Masses           TYPE MASS, when every type has a mass (the mass command's, else that of
                   its first particle)
  Atoms # sph      ID TYPE RHO ESPH CV X Y Z IX IY IZ, LAMMPS's column order: ESPH = m e
                   and CV = m cv are the particle's energy and heat capacity, as LAMMPS's,
                   IX IY IZ the image counts (dump fields ix iy iz)
  Velocities       ID VX VY VZ
sph keeps a mass per particle; a particle whose mass differs from its type's Masses value
gets a trailing comment "# mass M", which LAMMPS ignores and sph's read_data uses, and so do
e and cv ("# e E cv C") where ESPH/m or CV/m would not give them back exactly. Numbers are
written so that they read back exactly. nocoeff is accepted (no pair coefficients are
written anyway).

Example:
  write_data final.data)help",
          run};
}

}  // namespace sph::commands
