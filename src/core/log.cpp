#include "core/log.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/communicator.h"
#include "core/error.h"
#include "core/output_file.h"

namespace sph {

namespace {
// On several MPI ranks only rank 0 speaks: the others run the same commands and their
// messages would repeat its own (their errors are agreed with it first, see run_agreement.h).
bool quiet() {
  return !world().root();
}

}  // namespace

void Log::writeLine(std::FILE* f, std::string_view text) {
  if (quiet()) return;
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fputc('\n', f) != EOF;
  if (!written) noteFailure(f, errno);
}

void Log::noteFailure(std::FILE* f, int error) {
  if (f == logFile_ && logError_ == 0) logError_ = error;
  if (f == out_ && screenError_ == 0) screenError_ = error;
}

void Log::checkWrites() {
  if (logFile_ && std::fflush(logFile_) != 0) noteFailure(logFile_, errno);
  if (std::fflush(out_) != 0) noteFailure(out_, errno);
  if (logError_ != 0) {
    const std::string message =
        fmt::format("log: cannot write '{}': {}", logPath_, std::strerror(logError_));
    closeLogFile();  // so that the error itself is not written there again
    throw RunError(message);
  }
  if (screenError_ != 0) {
    const int error = std::exchange(screenError_, 0);
    screen_ = false;  // nothing more is tried there
    throw RunError(fmt::format("screen: cannot write standard output: {}", std::strerror(error)));
  }
}

Log::~Log() {
  closeLogFile();
}

void Log::openLogFile(const std::string& path, bool append) {
  std::FILE* f = nullptr;
  std::string failure;
  if (!quiet()) {
    try {
      f = openOutputStream(path, append);
    } catch (const RunError& e) {
      failure = e.what();
    }
  }
  failure = world().broadcast(failure);
  if (!failure.empty()) throw InputError("log: " + failure, 1);
  closeLogFile();
  logFile_ = f;
  logPath_ = path;
}

void Log::closeLogFile() {
  if (logFile_) std::fclose(logFile_);
  logFile_ = nullptr;
  logError_ = 0;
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

void Log::note(std::string_view text) {
  message(std::string("NOTE: ") + std::string(text));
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
