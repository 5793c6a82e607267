// Helpers for tests that run real programs (the built `sph`, tmux): a fresh temporary folder
// per test, and a fork/exec runner that feeds stdin and collects stdout, stderr and the exit
// status separately, without a shell in between (so no quoting is involved).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sphtest {

// The path of the built sph binary (the SPH_BINARY compile definition).
std::string sphBinary();

// A fresh folder /tmp/sphtest-XXXXXX, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  // path()/name
  std::string file(const std::string& name) const;
  // Writes (replaces) path()/name with exactly `text`; returns the full path.
  std::string write(const std::string& name, const std::string& text) const;
  // The whole content of path()/name; fails the test (throws) when it cannot be read.
  std::string read(const std::string& name) const;
  bool exists(const std::string& name) const;

 private:
  std::string path_;
};

struct RunResult {
  // The exit status when the program exited; 128 + N when killed by signal N; -1 when it
  // could not be started at all (then `err` says why).
  int status = -1;
  bool timedOut = false;  // killed after the time limit
  std::string out;
  std::string err;
};

struct RunOptions {
  std::string input;                                     // written to stdin, then closed
  std::string dir;                                       // working directory ("" = ours)
  std::vector<std::pair<std::string, std::string>> env;  // set (replacing) in the child
  double timeoutSeconds = 30.0;                          // then SIGKILL
  // Run as root, the child gives up root's powers (its capabilities, kept off across exec),
  // so that file permissions apply to it as to any user: a read-only folder stays read-only.
  // When that is not possible the child exits 126 with a reason on stderr.
  bool withoutRootPowers = false;
};

// Runs `program` (a path, or a name looked up in PATH) with `args` (not including argv[0]).
RunResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const RunOptions& options = {});

// Runs the built sph with `args`, `input` on stdin, in folder `dir`.
RunResult runSph(const std::vector<std::string>& args, const std::string& input,
                 const std::string& dir);

// Number of (possibly overlapping) occurrences of `needle` in `text`.
size_t countOf(const std::string& text, const std::string& needle);

}  // namespace sphtest
