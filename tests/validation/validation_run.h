#pragma once
// One validation case run in-process as a user would run it, for the [validation] tests.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "../commands/test_session.h"

namespace sph::test {

// Built with AddressSanitizer (scripts/test-sanitized), the longest validation runs stop early:
// there they check their code paths and stability, and the Release suite checks their errors.
#ifdef __SANITIZE_ADDRESS__
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

// Runs share/validation/CASE/CASE.sph in-process as a user would, after `settings` (lines such as
// "variable N index 20\n": index variables defined first win over the script's defaults), with
// its output (the script's variable out) in a fresh temporary folder /tmp/sph-CASE-XXXXXX (with
// '_' in CASE written '-') that is removed when the run goes out of scope.
class ValidationRun {
 public:
  explicit ValidationRun(const std::string& name, const std::string& settings = "")
      : out_(makeFolder(name)) {
    session_.session().log().setScreen(false);
    error_ = session_.run(settings + "variable out index " + out_ +
                          "\ninclude " SPH_SOURCE_DIR "/share/validation/" + name + "/" + name +
                          ".sph\n");
  }
  ~ValidationRun() { std::filesystem::remove_all(out_); }
  ValidationRun(const ValidationRun&) = delete;
  ValidationRun& operator=(const ValidationRun&) = delete;

  // The error the script stopped with, or nullopt when it ran to its end.
  const std::optional<std::string>& error() const { return error_; }
  // The output folder.
  const std::string& out() const { return out_; }
  TestSession& session() { return session_; }
  System& system() { return session_.session().system(); }

 private:
  static std::string makeFolder(std::string name) {
    for (char& c : name) c = c == '_' ? '-' : c;
    std::string pattern = "/tmp/sph-" + name + "-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create " + pattern);
    return pattern;
  }

  std::string out_;
  TestSession session_;
  std::optional<std::string> error_;
};

}  // namespace sph::test
