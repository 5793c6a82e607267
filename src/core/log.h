#pragma once
#include <cstdio>
#include <string>
#include <string_view>

namespace sph {

// The one way sph talks to people: normal output goes to the screen (stdout) and the log
// file; warnings and errors go to stderr and the log file, so a `-screen none` run or a
// piped run still shows what went wrong.
class Log {
 public:
  Log() = default;
  ~Log();
  Log(const Log&) = delete;
  Log& operator=(const Log&) = delete;

  void setScreen(bool on) { screen_ = on; }
  // Where screen output and warnings/errors go (stdout and stderr unless tests redirect).
  void setStreams(std::FILE* out, std::FILE* err) { out_ = out, err_ = err; }
  bool screen() const { return screen_; }
  // While muted, messages and warnings are dropped (read_restart replaying the commands that
  // printed them once already); errors still go out.
  void setMuted(bool on) { muted_ = on; }

  // Opens (or appends to) the log file; closes the previous one. Throws InputError.
  void openLogFile(const std::string& path, bool append);
  void closeLogFile();
  const std::string& logPath() const { return logPath_; }

  void message(std::string_view text);    // screen + log, newline added
  void toScreen(std::string_view text);   // screen only, newline added
  void toLogFile(std::string_view text);  // log only, newline added
  void note(std::string_view text);       // "NOTE: text", screen + log
  void warning(std::string_view text);    // "WARNING: text"
  void error(std::string_view text);      // text as given (already starts with "ERROR:")
  void flush();
  // Flushes both streams and throws RunError for the first write that failed since the last
  // check ("log: cannot write 'PATH': REASON", the log then closed; or "screen: cannot write
  // standard output: REASON", the screen then off): a full disk, a pipe whose reader left.
  // Called after every command and every step.
  void checkWrites();
  bool writeFailed() const { return logError_ != 0 || screenError_ != 0; }
  // A progress line that rewrites itself (\r), only when the screen is a terminal; never in
  // the log or piped output. clearProgress() wipes it before normal output.
  bool progressShown() const;
  void progress(std::string_view text);
  void clearProgress();

 private:
  void writeLine(std::FILE* f, std::string_view text);
  void noteFailure(std::FILE* f, int error);

  int logError_ = 0;     // errno of the first failed write to the log file
  int screenError_ = 0;  // ... and to the screen
  bool screen_ = true;
  bool muted_ = false;
  std::FILE* out_ = stdout;
  std::FILE* err_ = stderr;
  std::FILE* logFile_ = nullptr;
  bool progressVisible_ = false;
  std::string logPath_;
};

}  // namespace sph
