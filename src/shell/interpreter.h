#pragma once
#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

class Session;

// An error with where it happened, ready to print:
//   ERROR: <message> (FILE:LINE)
//     <the line>
//     <caret under the offending word>
class LocatedError : public std::runtime_error {
 public:
  LocatedError(const std::string& formatted) : std::runtime_error(formatted) {}
};

enum class EchoMode { None, Screen, Log, Both };

// Reads input lines from a stack of sources (files, stdin, the terminal), applies the input
// rules (comments, `&`, quotes, `$` substitution), and dispatches each command through the
// session's registry. Handles include, label/jump and next's "skip the next jump".
class Interpreter {
 public:
  static constexpr size_t kMaxIncludeDepth = 32;

  explicit Interpreter(Session& session);
  ~Interpreter();

  // Runs a whole script from a file or stream. Throws LocatedError at the first error (and
  // QuitRequest for `quit`).
  void runFile(const std::string& path);
  void runStream(std::istream& in, const std::string& name);

  // Executes one logical line. From a handler (`if`, `run every`) the line is nested in the
  // current one and errors carry the current location; from the terminal a source named
  // "terminal" is used. Throws LocatedError.
  void executeLine(const std::string& line);
  void executeTerminalLine(const std::string& line);

  // `include FILE`: reads FILE to its end as if typed here.
  void include(const std::string& path);
  // `jump FILE|SELF [LABEL]`.
  void jump(const std::string& file, const std::optional<std::string>& label);
  // `next` ran out of values: the next `jump` is skipped.
  void skipNextJump() { skipNextJump_ = true; }

  void setEcho(EchoMode mode) { echo_ = mode; }
  EchoMode echo() const { return echo_; }
  size_t depth() const { return sources_.size(); }
  // Name and line of the line being executed ("terminal" interactively).
  std::string location() const;

 private:
  struct Source;
  struct LogicalLine {
    std::string text;
    size_t line = 0;
  };

  void runTop();
  std::optional<LogicalLine> readLogicalLine(Source& source);
  void process(const std::string& raw, const std::string& where);
  void echoLine(const std::string& raw);
  std::unique_ptr<Source> openFile(const std::string& path, const std::string& command);

  Session& session_;
  std::vector<std::unique_ptr<Source>> sources_;
  EchoMode echo_ = EchoMode::Log;
  bool skipNextJump_ = false;
  std::int64_t linesExecuted_ = 0;  // for SessionLimits::maxLines
};

}  // namespace sph
