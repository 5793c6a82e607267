#include "output/dump_custom.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/communicator.h"
#include "core/error.h"
#include "core/output_file.h"
#include "io/binary_stream.h"
#include "output/vtu_writer.h"
#include "state/system.h"

namespace sph {

namespace {
// LAMMPS's letters for one direction: pp, ff or ss.
std::string boundaryLetters(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::Periodic:
      return "pp";
    case BoundaryKind::Fixed:
      return "ff";
    case BoundaryKind::Shrink:
      return "ss";
  }
  return "pp";
}

std::string valueText(double value, bool integer) {
  if (integer) return fmt::format("{}", static_cast<long long>(std::llround(value)));
  return fmt::format("{}", value);
}
}  // namespace

std::string dumpCustomSnapshot(const System& system, std::uint32_t groupBit,
                               const std::vector<OutputField>& fields) {
  const Particles& P = system.particles;
  std::vector<size_t> selected;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit) selected.push_back(i);
  }
  std::vector<std::vector<double>> columns;
  for (const OutputField& f : fields) columns.push_back(outputValues(system, f));

  std::string rows;
  for (size_t i : selected) {
    for (size_t k = 0; k < fields.size(); ++k) {
      rows += (k ? " " : "") + valueText(columns[k][i], fields[k].integer());
    }
    rows += "\n";
  }
  // On several MPI ranks rank 0 writes the rows of all, in rank order.
  const Communicator& comm = world();
  const std::int64_t count = comm.sum(static_cast<std::int64_t>(selected.size()));
  if (comm.parallel()) {
    const std::vector<char> all = comm.gather(std::vector<char>(rows.begin(), rows.end()));
    rows.assign(all.begin(), all.end());
    if (!comm.root()) return "";
  }

  const Box& box = system.box;
  std::string out =
      fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", system.step, count);
  out += fmt::format("ITEM: BOX BOUNDS {} {} {}\n", boundaryLetters(box.boundary[0]),
                     boundaryLetters(box.boundary[1]), boundaryLetters(box.boundary[2]));
  for (int d = 0; d < 3; ++d) out += fmt::format("{:<1.16e} {:<1.16e}\n", box.lo[d], box.hi[d]);
  out += "ITEM: ATOMS";
  for (const OutputField& f : fields) out += " " + f.name;
  out += "\n";
  return out + rows;
}

DumpCustom::DumpCustom(std::string id, std::string group, std::uint32_t groupBit, int every,
                       DumpCustomParams params)
    : Dump(std::move(id), std::move(group), groupBit, every),
      params_(std::move(params)),
      label_("dump " + this->id()) {}

std::string DumpCustom::describe() const {
  std::string names;
  for (const OutputField& f : params_.fields) names += " " + f.name;
  return fmt::format("custom every {} steps to {}, columns{}", every(), params_.file, names);
}

bool DumpCustom::usesCompute(const std::string& computeId) const {
  for (const OutputField& f : params_.fields) {
    if (!f.field && f.computeId == computeId) return true;
  }
  return false;
}

void DumpCustom::write(const System& system) {
  const bool perStep = params_.file.find('*') != std::string::npos;
  const std::string file = vtuStepFile(params_.file, system.step);
  try {
    const std::string text = dumpCustomSnapshot(system, groupBit(), params_.fields);
    // A file per step is replaced whole; one file for all steps grows by whole frames.
    if (!world().root()) {
      // rank 0 writes
    } else if (perStep || !written_) {
      writeOutputFile(file, text);
    } else {
      appendOutputFile(file, text);
    }
    written_ = true;
  } catch (const RunError& e) {
    throw RunError(fmt::format("{}: {}", label_, e.what()));
  }
}

void DumpCustom::writeState(BinaryWriter& out) const {
  out.boolean(written_);
}
void DumpCustom::readState(BinaryReader& in) {
  written_ = in.boolean();
}

}  // namespace sph
