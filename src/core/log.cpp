#include "core/log.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "io/path_policy.h"
#include "parallel/communicator.h"

namespace sph {

namespace {
// On several MPI ranks only rank 0 speaks: the others run the same commands and their
// messages would repeat its own (their errors are agreed with it first, see run_agreement.h).
bool quiet() {
  return !world().root();
}

void writeLine(std::FILE* f, std::string_view text) {
  if (quiet()) return;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fputc('\n', f);
}
}  // namespace

Log::~Log() {
  closeLogFile();
}

void Log::openLogFile(const std::string& path, bool append) {
  if (const auto why = pathRefusal(path)) {
    throw InputError("log: cannot write '" + path + "': " + *why, 1);
  }
  std::FILE* f = nullptr;
  std::string failure;
  if (!quiet()) {
    f = std::fopen(path.c_str(), append ? "a" : "w");
    if (!f) failure = std::strerror(errno);
  }
  failure = world().broadcast(failure);
  if (!failure.empty()) {
    throw InputError("log: cannot open '" + path + "' for writing: " + failure, 1);
  }
  closeLogFile();
  logFile_ = f;
  logPath_ = path;
}

void Log::closeLogFile() {
  if (logFile_) std::fclose(logFile_);
  logFile_ = nullptr;
  logPath_.clear();
}

void Log::message(std::string_view text) {
  toScreen(text);
  toLogFile(text);
}

void Log::toScreen(std::string_view text) {
  if (muted_) return;
  clearProgress();
  if (screen_) writeLine(out_, text);
}

void Log::toLogFile(std::string_view text) {
  if (logFile_ && !muted_) writeLine(logFile_, text);
}

void Log::warning(std::string_view text) {
  if (muted_) return;
  clearProgress();
  std::string line = "WARNING: ";
  line += text;
  std::fflush(out_);
  writeLine(err_, line);
  toLogFile(line);
}

void Log::error(std::string_view text) {
  clearProgress();
  std::fflush(out_);
  writeLine(err_, text);
  if (logFile_) writeLine(logFile_, text);
}

bool Log::progressShown() const {
  return !world().parallel() && screen_ && isatty(fileno(out_));
}

void Log::progress(std::string_view text) {
  if (!progressShown()) return;
  std::fprintf(out_, "\r\033[K%.*s", static_cast<int>(text.size()), text.data());
  std::fflush(out_);
  progressVisible_ = true;
}

void Log::clearProgress() {
  if (!progressVisible_) return;
  std::fputs("\r\033[K", out_);
  progressVisible_ = false;
}

void Log::flush() {
  std::fflush(out_);
  if (logFile_) std::fflush(logFile_);
}

}  // namespace sph
