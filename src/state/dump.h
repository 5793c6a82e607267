#pragma once
#include <cstdint>
#include <string>

namespace sph {

struct System;
class BinaryWriter;
class BinaryReader;

// A dump: particle snapshots written every `every` steps (and by write_dump once).
class Dump {
 public:
  Dump(std::string id, std::string group, std::uint32_t groupBit, int every)
      : id_(std::move(id)), group_(std::move(group)), groupBit_(groupBit), every_(every) {}
  virtual ~Dump() = default;

  const std::string& id() const { return id_; }
  const std::string& group() const { return group_; }
  std::uint32_t groupBit() const { return groupBit_; }
  int every() const { return every_; }
  void setEvery(int every) { every_ = every; }
  // dump_modify first yes (LAMMPS's): also write at the start of the next run, whatever its
  // step.
  bool first() const { return first_; }
  void setFirst(bool first) { first_ = first, firstWritten = false; }

  virtual std::string style() const = 0;
  virtual std::string describe() const = 0;
  // Writes the snapshot of the current step. Throws RunError when the file cannot be written.
  virtual void write(const System& system) = 0;

  // What the dump has written so far beyond lastWrittenStep (the files of its collection,
  // whether its file was started), for restart files. Throws BinaryFormatError.
  virtual void writeState(BinaryWriter&) const {}
  virtual void readState(BinaryReader&) {}

  // The step last written, so consecutive runs do not write the same step twice.
  std::int64_t lastWrittenStep = -1;
  bool firstWritten = false;  // the snapshot `first` asks for is written

 private:
  std::string id_, group_;
  std::uint32_t groupBit_;
  int every_;
  bool first_ = false;
};

}  // namespace sph
