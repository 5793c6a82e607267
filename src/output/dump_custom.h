#pragma once
#include <string>
#include <vector>

#include "output/particle_fields.h"
#include "state/dump.h"

namespace sph {

// What `dump ID G custom N FILE FIELDS...` (and `write_dump G custom FILE FIELDS...`) says,
// validated: one-component particle fields and per-particle computes.
struct DumpCustomParams {
  std::string file;  // with '*': one file per step; without: snapshots appended
  std::vector<OutputField> fields;
};

// The LAMMPS text dump format, as LAMMPS's dump custom writes it and OVITO and the LAMMPS
// tools read it:
//   ITEM: TIMESTEP / step / ITEM: NUMBER OF ATOMS / n / ITEM: BOX BOUNDS xx yy zz /
//   lo hi (three lines, %-1.16e) / ITEM: ATOMS FIELDS... / one line per particle
// with the boundary letters pp, ff or ss per direction; integers as integers, reals as the
// shortest text that reads back exactly. On several MPI ranks (collective): every rank's
// particles, in rank order, on rank 0, and "" on the others.
std::string dumpCustomSnapshot(const System& system, std::uint32_t groupBit,
                               const std::vector<OutputField>& fields);

class DumpCustom : public Dump {
 public:
  DumpCustom(std::string id, std::string group, std::uint32_t groupBit, int every,
             DumpCustomParams params);

  std::string style() const override { return "custom"; }
  std::string describe() const override;
  // One snapshot: FILE with '*' = step (overwritten), or appended to FILE (the first write of
  // this dump truncates it, as LAMMPS does when the dump is defined). Missing parent folders
  // are created. Throws RunError "dump ID: cannot write ...".
  void write(const System& system) override;
  void writeState(BinaryWriter& out) const override;
  void readState(BinaryReader& in) override;

  const DumpCustomParams& params() const { return params_; }
  bool usesCompute(const std::string& computeId) const;
  void setLabel(std::string label) { label_ = std::move(label); }

 private:
  DumpCustomParams params_;
  bool written_ = false;
  std::string label_;
};

}  // namespace sph
