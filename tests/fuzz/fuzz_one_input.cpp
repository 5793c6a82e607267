#include "fuzz/fuzz_one_input.h"

#include <omp.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/registry.h"
#include "app/session.h"
#include "core/error.h"
#include "core/path_policy.h"
#include "shell/interpreter.h"

namespace sph::fuzz {

namespace fs = std::filesystem;

namespace {
std::string& scratchFolder() {
  static std::string folder;
  return folder;
}
// The scratch folder goes with the process (it is the working directory until then).
void removeScratchFolder() {
  std::error_code ignored;
  fs::remove_all(scratchFolder(), ignored);
}
}  // namespace

std::string prepareProcess() {
  static const bool prepared = [] {
    std::string pattern = (fs::temp_directory_path() / "sph-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot make a scratch folder");
    scratchFolder() = pattern;
    std::atexit(removeScratchFolder);
    fs::current_path(pattern);
    setFilesConfined(true);
    omp_set_num_threads(1);
    return true;
  }();
  (void)prepared;
  return scratchFolder();
}

std::string runOneInput(std::string_view input) {
  const std::string folder = prepareProcess();
  std::string error;
  {
    static std::FILE* sink = std::fopen("/dev/null", "w");
    Session session(commandRegistry());
    session.safeMode = true;
    session.limits.maxParticles = kMaxParticles;
    session.limits.maxRunSteps = kMaxRunSteps;
    session.limits.maxLines = kMaxLines;
    session.log().setStreams(sink, sink);
    std::istringstream in{std::string(input)};
    try {
      session.interpreter().runStream(in, "fuzz");
    } catch (const LocatedError& e) {
      error = e.what();
    } catch (const QuitRequest&) {
    }
  }
  // Whatever the input wrote goes, so that inputs do not see each other's files.
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(folder, ignored)) fs::remove_all(entry, ignored);
  return error;
}

std::vector<std::string> seedFiles(const std::string& sourceDir) {
  std::vector<std::string> files;
  for (const char* folder : {"share", "tests/fuzz/seeds"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(sourceDir) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".sph")) files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {
std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

std::string seedInput(const std::string& sourceDir, const std::string& file) {
  const bool shared = file.find("/share/") != std::string::npos;
  return (shared ? readFile(fs::path(sourceDir) / "tests/fuzz/share_preamble.sph") : "") +
         readFile(file);
}

}  // namespace sph::fuzz
