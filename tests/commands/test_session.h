#pragma once
// An in-process session for command tests: runs script text through the real interpreter and
// registry and captures what it prints.
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "app/registry.h"
#include "app/session.h"
#include "core/error.h"
#include "shell/interpreter.h"

namespace sph::test {

class TestSession {
 public:
  TestSession() : out_(std::tmpfile()), err_(std::tmpfile()), session_(commandRegistry()) {
    session_.log().setStreams(out_, err_);
  }
  ~TestSession() {
    std::fclose(out_);
    std::fclose(err_);
  }

  // Runs `script` as stdin; returns the formatted error, or nullopt when it ran cleanly.
  std::optional<std::string> run(const std::string& script, const std::string& name = "in.test") {
    std::istringstream in(script);
    try {
      session_.interpreter().runStream(in, name);
    } catch (const LocatedError& e) {
      return std::string(e.what());
    } catch (const QuitRequest& q) {
      quitStatus = q.status;
    }
    return std::nullopt;
  }

  // The first line of the error a one-line script gives ("" if none).
  std::string errorOf(const std::string& line) {
    const auto error = run(line + "\n");
    if (!error) return "";
    return error->substr(0, error->find('\n'));
  }

  // What was printed to the screen (stdout) or to stderr since the last call.
  std::string output() { return drain(out_, outRead_); }
  std::string errors() { return drain(err_, errRead_); }

  Session& session() { return session_; }
  std::optional<int> quitStatus;

 private:
  static std::string drain(std::FILE* f, long& alreadyRead) {
    std::fflush(f);
    std::fseek(f, alreadyRead, SEEK_SET);
    std::string text;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
    alreadyRead = std::ftell(f);
    return text;
  }

  long outRead_ = 0, errRead_ = 0;
  std::FILE* out_;
  std::FILE* err_;
  Session session_;
};

}  // namespace sph::test
