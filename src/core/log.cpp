#include "core/log.h"

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace sph {

namespace {
void writeLine(std::FILE* f, std::string_view text) {
  std::fwrite(text.data(), 1, text.size(), f);
  std::fputc('\n', f);
}
}  // namespace

Log::~Log() {
  closeLogFile();
}

void Log::openLogFile(const std::string& path, bool append) {
  std::FILE* f = std::fopen(path.c_str(), append ? "a" : "w");
  if (!f) {
    throw InputError("log: cannot open '" + path + "' for writing: " + std::strerror(errno), 1);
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
  if (screen_) writeLine(out_, text);
}

void Log::toLogFile(std::string_view text) {
  if (logFile_) writeLine(logFile_, text);
}

void Log::warning(std::string_view text) {
  std::string line = "WARNING: ";
  line += text;
  std::fflush(out_);
  writeLine(err_, line);
  toLogFile(line);
}

void Log::error(std::string_view text) {
  std::fflush(out_);
  writeLine(err_, text);
  toLogFile(text);
}

void Log::flush() {
  std::fflush(out_);
  if (logFile_) std::fflush(logFile_);
}

}  // namespace sph
