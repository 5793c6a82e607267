#pragma once
#include <optional>
#include <string>
#include <vector>

#include "output/particle_fields.h"
#include "output/vtu_writer.h"
#include "state/dump.h"

namespace sph {

// What `dump ID G vtu N FILE [FIELDS...]` (and `write_dump G vtu FILE`) says, validated.
struct DumpVtuParams {
  std::string file;                 // a pattern whose '*' becomes the step
  std::vector<OutputField> fields;  // asked for beyond the defaults
  bool collection = true;           // keep BASE.pvd and BASE.vtu.series up to date
};

// The point-data arrays every VTU dump writes: id type mass velocity rho p.
std::vector<OutputField> defaultVtuFields();

// A VTU time series: at each output step one VTK XML unstructured grid of the group's owned
// particles (positions as points, one VTK_VERTEX cell each, TimeValue = simulation time), and
// with `collection` the .pvd and .vtu.series beside them.
class DumpVtu : public Dump {
 public:
  DumpVtu(std::string id, std::string group, std::uint32_t groupBit, int every,
          DumpVtuParams params);

  std::string style() const override { return "vtu"; }
  std::string describe() const override;
  // Writes FILE with '*' = system.step. Throws RunError "dump ID: cannot write ...".
  void write(const System& system) override;
  void writeState(BinaryWriter& out) const override;
  void readState(BinaryReader& in) override;

  // The arrays written: the defaults, then the requested fields not among them.
  const std::vector<OutputField>& fields() const { return fields_; }
  const DumpVtuParams& params() const { return params_; }
  // The collection (nullopt without one): its paths and the files listed so far.
  const std::optional<VtuCollection>& collection() const { return collection_; }
  bool usesCompute(const std::string& computeId) const;
  // How errors name this writer ("dump ID" unless set, e.g. "write_dump").
  void setLabel(std::string label) { label_ = std::move(label); }

 private:
  DumpVtuParams params_;
  std::vector<OutputField> fields_;
  std::optional<VtuCollection> collection_;
  std::string label_;
};

// The snapshot a VTU dump of group `groupBit` would write now (for writers and tests).
VtuSnapshot vtuSnapshot(const System& system, std::uint32_t groupBit,
                        const std::vector<OutputField>& fields);

}  // namespace sph
