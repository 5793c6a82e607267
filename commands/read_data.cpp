// read_data FILE
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/error.h"
#include "io/data_file.h"
#include "neighbor/periodic_ghosts.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, 1, "FILE");
  System& s = session.system();
  if (s.box.defined) {
    args.failWith(0, "the box exists already; read_data defines it (use clear to start again)");
  }
  DataFileContents data;
  try {
    data = readDataFile(args[1]);
  } catch (const DataFileError& e) {
    args.failWith(1, e.what());
  } catch (const RunError& e) {
    throw RunError(
        fmt::format("read_data: {} while reading '{}'; nothing was read", e.what(), args[1]));
  }
  if (static_cast<double>(data.particles.owned()) > session.limits.maxParticles) {
    args.failWith(1, fmt::format("{}: expected at most {:.0f} particles, got {}", args[1],
                                 session.limits.maxParticles, data.particles.owned()));
  }
  Box box;
  box.boundary = s.box.boundary;
  box.lo = data.lo;
  box.hi = data.hi;
  box.defined = true;
  if (s.dimension == 2 && !(box.lo.z() <= 0.0 && box.hi.z() > 0.0)) {
    args.failWith(1, fmt::format("{}: expected z bounds that hold z = 0 in 2D (zlo <= 0 < zhi), "
                                 "got {} {}",
                                 args[1], box.lo.z(), box.hi.z()));
  }
  Particles& P = data.particles;
  wrapPeriodic(P, box, s.dimension);  // into [lo, hi) along periodic axes, images counted
  for (size_t i = 0; i < P.owned(); ++i) {
    if (s.dimension == 2 && (P.x[i].z() != 0.0 || P.v[i].z() != 0.0)) {
      args.failWith(
          1, fmt::format("{}: atom {} has a non-zero z or vz in a 2D scene", args[1], P.id[i]));
    }
    if (!box.inside(P.x[i], s.dimension)) {
      const Vec3 x = P.x[i];
      args.failWith(1, fmt::format("{}: atom {} at ({}, {}, {}) is outside the box", args[1],
                                   P.id[i], x.x(), x.y(), x.z()));
    }
  }
  P.setDimension(s.dimension);  // the file gives 3 components; z is 0 in 2D (checked above)
  s.box = box;
  s.ntypes = data.ntypes;
  s.typeMass = data.typeMass;
  s.particles = std::move(data.particles);
  s.decompose();
  const std::int64_t total = static_cast<std::int64_t>(s.particles.owned());
  s.keepOwnedParticles();
  session.log().message(fmt::format("Read {} atoms of {} types from {}", total, s.ntypes, args[1]));
}
}  // namespace

Entry readDataEntry() {
  return {EntryKind::Command,
          "read_data",
          "read the box and particles from a LAMMPS data file",
          "read_data FILE",
          R"help(Creates the box and the particles from a LAMMPS data file for atom_style sph (in
place of create_box and create_atoms; the boundary and dimension commands come before it).

Header: "N atoms", "T atom types", "XLO XHI xlo xhi", "YLO YHI ylo yhi", "ZLO ZHI zlo zhi"
(missing bounds default to -0.5 0.5, as in LAMMPS). Sections:
  Masses            TYPE MASS (kg)
  Atoms # sph       ID TYPE RHO ESPH CV X Y Z [IX IY IZ]  (LAMMPS's sph columns: ESPH and
                    CV are the particle's energy and heat capacity, so sph's specific e and
                    cv are ESPH/m and CV/m; IX IY IZ are the image counts, the dump fields
                    ix iy iz; a trailing "# mass M e E cv C", any of the three, gives that
                    particle's own mass, e and cv, as write_data writes them where the
                    columns would not give them back exactly)
  Velocities        ID VX VY VZ
A particle's mass is its "# mass" if given, else its type's Masses value, else 0. Positions
outside the box are wrapped along periodic axes (their image counts follow) and an error
along the others; in 2D z
and vz must be 0. Comments and blank lines are allowed anywhere; errors name the line.

Example:
  read_data dambreak.data)help",
          run};
}

}  // namespace sph::commands
