#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "domain/box.h"
#include "particles/particles.h"

namespace sph {

// LAMMPS data files for atom_style sph.
//
// Layout (LAMMPS's own): a title line; a header with "N atoms", "T atom types" and
// "LO HI xlo xhi" / "ylo yhi" / "zlo zhi"; then sections, each a keyword line, a blank line and
// one line per entry:
//   Masses            TYPE MASS                  (when every type has a mass)
//   Atoms # sph       ID TYPE RHO ESPH CV X Y Z IX IY IZ  (LAMMPS's atom_style sph columns)
//   Velocities        ID VX VY VZ
// CV (heat capacity) is written as 1.0 and ignored on reading. sph stores a mass per particle
// where LAMMPS's sph style takes it from Masses per type: a particle whose mass differs from
// its type's Masses value gets a trailing comment "# mass M" on its Atoms line, which LAMMPS
// ignores and sph reads back, so files written by sph round-trip exactly and still load in
// LAMMPS. Numbers are written in the shortest form that reads back to the same double.
//
// Reading accepts comments (#) and blank lines anywhere, image flags after z or none (0),
// header lines for bonds/angles/dihedrals/impropers with a count of 0, and
// "0 0 0 xy xz yz". Anything else is an error naming the file and the line.

// What a data file holds.
struct DataFileContents {
  std::string title;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  int ntypes = 0;
  std::vector<double> typeMass;  // 1..ntypes; 0 where the file has no Masses
  Particles particles;           // owned only: id type x v mass rho e (group mask: all)
};

// A malformed or unreadable data file; the message starts with "FILE:LINE: " (or "FILE: ").
class DataFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a data file; throws DataFileError, or RunError "interrupted (...)" when a signal asks
// to stop (a huge file).
DataFileContents readDataFile(const std::string& path);

// Writes the box, types and owned particles of a scene. typeMass (1..ntypes, 0 = not set)
// gives the Masses section; a type without one takes the mass of its first particle, and
// the section is left out when some type still has none. Throws DataFileError.
void writeDataFile(const std::string& path, const std::string& title, const Box& box, int ntypes,
                   const std::vector<double>& typeMass, const Particles& particles);

}  // namespace sph
