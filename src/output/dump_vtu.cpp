#include "output/dump_vtu.h"

#include <fmt/format.h>

#include "core/communicator.h"
#include "core/error.h"
#include "io/binary_stream.h"
#include "state/system.h"

namespace sph {

std::vector<OutputField> defaultVtuFields() {
  std::vector<OutputField> out;
  for (const char* name : {"id", "type", "mass", "velocity", "rho", "p"}) {
    out.push_back(particleOutputField(*findParticleField(name)));
  }
  return out;
}

DumpVtu::DumpVtu(std::string id, std::string group, std::uint32_t groupBit, int every,
                 DumpVtuParams params)
    : Dump(std::move(id), std::move(group), groupBit, every),
      params_(std::move(params)),
      fields_(defaultVtuFields()),
      label_("dump " + this->id()) {
  for (const OutputField& f : params_.fields) {
    bool present = false;
    for (const OutputField& g : fields_) present = present || g.name == f.name;
    if (!present) fields_.push_back(f);
  }
  if (params_.collection) collection_.emplace(vtuCollectionBase(params_.file));
}

std::string DumpVtu::describe() const {
  std::string names;
  for (const OutputField& f : fields_) names += " " + f.name;
  return fmt::format("vtu every {} steps to {}{}, arrays{}", every(), params_.file,
                     collection_ ? " (collection " + collection_->pvdPath() + ")" : "", names);
}

bool DumpVtu::usesCompute(const std::string& computeId) const {
  for (const OutputField& f : fields_) {
    if (!f.field && f.computeId == computeId) return true;
  }
  return false;
}

VtuSnapshot vtuSnapshot(const System& system, std::uint32_t groupBit,
                        const std::vector<OutputField>& fields) {
  const Particles& P = system.particles;
  std::vector<size_t> selected;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit) selected.push_back(i);
  }
  VtuSnapshot s;
  s.time = system.time;
  s.points.reserve(selected.size());
  for (size_t i : selected) s.points.push_back(P.x[i]);
  const bool everyone = selected.size() == P.owned();
  for (const OutputField& f : fields) {
    std::vector<double> all = outputValues(system, f);
    const auto nc = static_cast<size_t>(f.components());
    VtuArray a{f.name, f.components(), f.integer(), {}};
    if (everyone) {
      a.values = std::move(all);
    } else {
      a.values.reserve(selected.size() * nc);
      for (size_t i : selected) {
        for (size_t c = 0; c < nc; ++c) a.values.push_back(all[i * nc + c]);
      }
    }
    s.arrays.push_back(std::move(a));
  }
  return s;
}

void DumpVtu::write(const System& system) {
  try {
    const std::string file = vtuStepFile(params_.file, system.step);
    const Communicator& comm = world();
    if (!comm.parallel()) {
      writeVtu(file, vtuSnapshot(system, groupBit(), fields_));
      if (collection_) collection_->add(file, system.time);
      return;
    }
    const VtuSnapshot snapshot = vtuSnapshot(system, groupBit(), fields_);
    writeVtu(vtuPieceFile(file, comm.rank()), snapshot);
    if (comm.root()) {
      writePvtu(file, snapshot, comm.size());
      if (collection_) collection_->add(pvtuFile(file), system.time);
    }
  } catch (const RunError& e) {
    throw RunError(fmt::format("{}: {}", label_, e.what()));
  }
}

void DumpVtu::writeState(BinaryWriter& out) const {
  out.boolean(collection_.has_value());
  if (!collection_) return;
  out.u64(collection_->items().size());
  for (const VtuCollection::Item& item : collection_->items())
    out.str(item.name), out.f64(item.time);
}

void DumpVtu::readState(BinaryReader& in) {
  if (in.boolean() != collection_.has_value()) {
    throw BinaryFormatError(
        fmt::format("the state of dump {} does not match its definition (its collection)", id()));
  }
  if (!collection_) return;
  std::vector<VtuCollection::Item> items(in.count(16));
  for (VtuCollection::Item& item : items) item.name = in.str(), item.time = in.f64();
  collection_->restoreItems(std::move(items));
}

}  // namespace sph
