// Files are replaced whole or not at all, and appended by whole pieces; a failed write names
// the path and the reason.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/atomic_file.h"

namespace fs = std::filesystem;
using namespace sph;

namespace {
fs::path freshDir() {
  const fs::path dir = fs::temp_directory_path() / "sph_test_atomic_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string errorOf(void (*write)(const std::string&, std::string_view), const std::string& path) {
  try {
    write(path, "text\n");
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("writeFileAtomically replaces a file whole and leaves nothing else", "[io]") {
  const fs::path dir = freshDir();
  const fs::path file = dir / "sub" / "out.txt";
  writeFileAtomically(file.string(), "first\n");
  CHECK(read(file) == "first\n");
  writeFileAtomically(file.string(), std::string(1 << 20, 'x'));
  CHECK(read(file) == std::string(1 << 20, 'x'));
  CHECK(entries(file.parent_path()) == 1);  // no temporary file left behind
}

TEST_CASE("a failed atomic write leaves the target as it was and no temporary file",
          "[io]") {
  const fs::path dir = freshDir();
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");  // rename cannot replace a non-empty folder
  const std::string error = errorOf(writeFileAtomically, target.string());
  CHECK(error.rfind("cannot write '" + target.string() + "': ", 0) == 0);
  CHECK(error.size() > target.string().size() + 17);  // a reason follows
  CHECK(fs::is_directory(target / "inside"));
  CHECK(entries(dir) == 1);
  CHECK(errorOf(writeFileAtomically, "/proc/nonexistent/x.txt") ==
        "cannot write '/proc/nonexistent/x.txt': cannot create folder '/proc/nonexistent': No "
        "such file or directory");
}

TEST_CASE("appendToFile grows a file, and a full disk is an error naming the path", "[io]") {
  const fs::path dir = freshDir();
  const fs::path file = dir / "series.txt";
  appendToFile(file.string(), "a\n");
  appendToFile(file.string(), "b\n");
  CHECK(read(file) == "a\nb\n");
  // /dev/full fails every write with ENOSPC, as a full disk does.
  CHECK(errorOf(appendToFile, "/dev/full") == "cannot write '/dev/full': No space left on device");
}
