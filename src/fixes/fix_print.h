#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "state/fix.h"

namespace sph {

// What `fix ID G print N "TEXT" [file F|append F] [screen yes|no] [title T]` says, validated.
struct FixPrintParams {
  std::int64_t every = 1;
  std::string text;  // substituted ($NAME, ${NAME}, $(EXPR)) each time it is printed
  std::string file;  // "" = none
  bool append = false;
  bool screen = true;
  std::string title;  // the first line of a new file (file F only)
};

// LAMMPS's fix print: TEXT, with variables substituted, every N steps (on the steps that are
// multiples of N, the first step of a run included) to the screen, the log and a file: a time
// series without splitting the run into chunks. The file is created (or, with append, added
// to) when the fix is defined.
class FixPrint : public Fix {
 public:
  using Substitute = std::function<std::string(const std::string&)>;
  // Throws InputError when the file cannot be written. continueFile: the fix is being
  // restored from a restart file, so its file holds what the first part of the run printed
  // and is appended to, not started again.
  FixPrint(std::string id, std::string group, std::uint32_t groupBit, FixPrintParams params,
           Substitute substitute, bool continueFile = false);
  std::string style() const override { return "print"; }
  std::string describe() const override;
  void setup(RunContext& context) override { print(context); }
  void endOfStep(RunContext& context) override { print(context); }
  void writeState(BinaryWriter& out) const override;
  void readState(BinaryReader& in) override;

 private:
  void print(RunContext& context);

  FixPrintParams params_;
  Substitute substitute_;
  std::int64_t lastPrinted_ = -1;
};

}  // namespace sph
