#include "fixes/fix_print.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/output_file.h"
#include "core/run_agreement.h"
#include "io/binary_stream.h"
#include "state/run_context.h"

namespace sph {

namespace {
// Starts the file: replaced by the title line, or (appending) created if missing.
void openFile(const std::string& file, bool append, const std::string& firstLine) {
  try {
    const std::string text = firstLine.empty() ? "" : firstLine + "\n";
    if (append) {
      appendOutputFile(file, text, false);
    } else {
      writeOutputFile(file, text);
    }
  } catch (const RunError& e) {
    throw InputError(fmt::format("fix print: {}", e.what()));
  }
}
}  // namespace

FixPrint::FixPrint(std::string id, std::string group, std::uint32_t groupBit, FixPrintParams params,
                   Substitute substitute, bool continueFile)
    : Fix(std::move(id), std::move(group), groupBit),
      params_(std::move(params)),
      substitute_(std::move(substitute)) {
  if (params_.file.empty()) return;
  if (params_.title.empty()) params_.title = "# Fix print output for fix " + this->id();
  const bool append = params_.append || continueFile;
  // Rank 0 writes the file; a failure there is every rank's.
  agreeOnFailure(world(), [&] {
    if (world().root()) openFile(params_.file, append, append ? "" : params_.title);
  });
}

void FixPrint::writeState(BinaryWriter& out) const {
  out.i64(lastPrinted_);
}
void FixPrint::readState(BinaryReader& in) {
  lastPrinted_ = in.i64();
}

std::string FixPrint::describe() const {
  return fmt::format("print every {} steps: \"{}\"{}", params_.every, params_.text,
                     params_.file.empty() ? "" : " to " + params_.file);
}

void FixPrint::print(RunContext& context) {
  const std::int64_t step = context.system.step;
  if (step % params_.every != 0 || step == lastPrinted_) return;
  lastPrinted_ = step;
  std::string text;
  try {
    text = substitute_(params_.text);
  } catch (const std::exception& e) {
    throw RunError(fmt::format("fix {} print at step {}: {}", id(), step, e.what()));
  }
  if (!params_.file.empty() && world().root()) {
    try {
      appendOutputFile(params_.file, text + "\n", false);
    } catch (const RunError& e) {
      throw RunError(fmt::format("fix {} print at step {}: {}", id(), step, e.what()));
    }
  }
  if (params_.screen) context.log.toScreen(text);
  context.log.toLogFile(text);
}

}  // namespace sph
