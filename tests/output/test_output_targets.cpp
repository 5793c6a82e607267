// Every command that writes a file, against what a path may name besides a regular file: a
// character device (a private node made with mknod), a FIFO with a reader and one without, a
// symbolic link (relative and absolute) and a read-only folder. Each leaves the node, FIFO or
// link as it was, and gives the exact ERROR line or the complete content (that of the same
// command writing a regular file).
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "commands/test_session.h"
#include "core/output_file.h"
#include "shell/run_binary.h"

namespace fs = std::filesystem;
using sph::test::TestSession;
using sphtest::TempDir;

namespace {
// A small 2D patch of water that runs.
const std::string kScene =
    "dimension 2\nunits si\natom_style sph\nboundary f f p\n"
    "lattice sq 0.001 origin 0.5 0.5 0\nregion box block -10 20 -10 20 -0.5 0.5\n"
    "create_box 1 box\nregion fluid block 0 4 0 4 INF INF\ncreate_atoms 1 region fluid\n"
    "pair_style sph wendland 0.0013 artVisc 0.1 0 20 1.69e-8\npair_coeff * *\n"
    "fix eos all sph/pressure Tait 5.7e4 1000 7\nfix rho all sph/density/continuity\n"
    "fix nve all nve/sph\nset group all mass auto 1000\ntimestep 1e-5\nthermo 0\n";

// A command that writes one file once, and the start of its ERROR line. The file is `file`
// in the folder the test gives; the command names it as `argument` ("*": the step).
struct Writer {
  const char* name;
  const char* script;  // {} is the argument
  const char* file;
  const char* argument;
  const char* errorStart;
};

const Writer kWriters[] = {
    {"write_restart", "write_restart {}\n", "out", "out", "write_restart: "},
    {"write_data", "write_data {}\n", "out", "out", "write_data: "},
    {"write_dump custom", "write_dump all custom {} id x y\n", "out", "out", "write_dump: "},
    {"write_dump vtu", "write_dump all vtu {}\n", "out.vtu", "out.vtu", "write_dump: "},
    {"dump custom", "dump d all custom 1 {} id x y\nrun 0\n", "out", "out", "dump d: "},
    {"dump vtu (and its .pvd and .series)", "dump v all vtu 1 {}\nrun 0\n", "out_0.vtu",
     "out_*.vtu", "dump v: "},
    {"restart", "restart 1 {}\nrun 1\n", "out", "out", "restart: at step 1: "},
    {"fix print", "fix p all print 1 \"step $(step)\" file {} screen no\nrun 0\n", "out", "out",
     "fix print: "},
    {"print", "print hello file {} screen no\n", "out", "out", "print: "},
    {"print append", "print hello append {} screen no\n", "out", "out", "print: "},
    {"log", "log {}\nprint logged\nlog none\n", "out", "out", "log: "},
};

// The writer's script for writing into `folder`.
std::string scriptFor(const Writer& w, const std::string& folder) {
  return kScene + fmt::format(fmt::runtime(w.script), folder + "/" + w.argument);
}

// The first line of the error without the script location after it, "" when the script ran
// cleanly.
std::string firstErrorLine(TestSession& t, const std::string& script) {
  const auto error = t.run(script);
  if (!error) return "";
  const std::string line = error->substr(0, error->find('\n'));
  return line.substr(0, line.rfind(" (in.test:"));
}

// What the writer puts in a regular file in dir/`folder` (restart files hold the commands,
// paths included, so the content is compared at the same path); the folder is left empty.
std::string referenceContent(const Writer& w, const TempDir& dir, const std::string& folder) {
  fs::create_directories(dir.file(folder));
  {
    TestSession t;
    REQUIRE(firstErrorLine(t, scriptFor(w, dir.file(folder))) == "");
  }
  const std::string text = dir.read(folder + "/" + w.file);
  for (const auto& entry : fs::directory_iterator(dir.file(folder))) fs::remove(entry.path());
  return text;
}

// Reads a FIFO from before the writer comes until told to stop. Its end stays open all along,
// so a writer that opens the FIFO several times always finds a reader.
class FifoReader {
 public:
  explicit FifoReader(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK)) {
    REQUIRE(fd_ >= 0);
    thread_ = std::thread([this] {
      char buffer[65536];
      while (true) {
        const bool last = stop_;  // read once more after the stop, then leave
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n > 0) {
          text_.append(buffer, static_cast<size_t>(n));
        } else if (last) {
          return;
        } else {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      }
    });
  }
  ~FifoReader() { ::close(fd_); }
  // Everything read, once the writer is done.
  std::string finish() {
    stop_ = true;
    thread_.join();
    return text_;
  }

 private:
  int fd_;
  std::atomic<bool> stop_{false};
  std::string text_;
  std::thread thread_;
};
}  // namespace

TEST_CASE("every writer writes through a symbolic link, relative or absolute", "[output]") {
  for (const Writer& w : kWriters) {
    for (const bool relative : {true, false}) {
      DYNAMIC_SECTION(w.name << (relative ? ", relative link" : ", absolute link")) {
        TempDir dir;
        const std::string folder = dir.file("links");
        const std::string expected = referenceContent(w, dir, "links");
        fs::create_directories(dir.file("data"));
        const fs::path link = folder + "/" + w.file;
        const fs::path target =
            relative ? fs::path("../data/target") : fs::path(dir.file("data/target"));
        fs::create_symlink(target, link);
        TestSession t;
        REQUIRE(firstErrorLine(t, scriptFor(w, folder)) == "");
        CHECK(fs::is_symlink(fs::symlink_status(link)));
        CHECK(fs::read_symlink(link) == target);
        CHECK(dir.read("data/target") == expected);
      }
    }
  }
}

TEST_CASE("every writer writes a FIFO's reader the whole content, or names a FIFO without one",
          "[output]") {
  sph::ignoreBrokenPipes();
  for (const Writer& w : kWriters) {
    DYNAMIC_SECTION(w.name) {
      TempDir dir;
      const std::string folder = dir.file("out");
      const std::string expected = referenceContent(w, dir, "out");
      const std::string fifo = folder + "/" + w.file;
      REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
      {
        TestSession t;
        CHECK(firstErrorLine(t, scriptFor(w, folder)) ==
              fmt::format("ERROR: {}cannot write '{}': no process is reading this FIFO",
                          w.errorStart, fifo));
      }
      {
        FifoReader reader(fifo);
        TestSession t;
        const std::string error = firstErrorLine(t, scriptFor(w, folder));
        const std::string received = reader.finish();
        CHECK(error == "");
        CHECK(received == expected);
      }
      CHECK(fs::is_fifo(fifo));
    }
  }
}

TEST_CASE("every writer writes a character device in place and reports its failure", "[output]") {
  if (::geteuid() != 0) {
    WARN("skipped: mknod of a private device node needs root");
    return;
  }
  for (const Writer& w : kWriters) {
    DYNAMIC_SECTION(w.name) {
      TempDir dir;
      // Private copies of /dev/null (1, 3) and /dev/full (1, 7).
      fs::create_directories(dir.file("null"));
      fs::create_directories(dir.file("full"));
      const std::string null = dir.file("null") + "/" + w.file;
      const std::string full = dir.file("full") + "/" + w.file;
      REQUIRE(::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
      REQUIRE(::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0);
      {
        TestSession t;
        CHECK(firstErrorLine(t, scriptFor(w, dir.file("null"))) == "");
      }
      {
        TestSession t;
        CHECK(
            firstErrorLine(t, scriptFor(w, dir.file("full"))) ==
            fmt::format("ERROR: {}cannot write '{}': No space left on device", w.errorStart, full));
      }
      for (const auto& [node, minorNumber] : {std::pair{null, 3u}, std::pair{full, 7u}}) {
        struct stat st {};
        REQUIRE(::stat(node.c_str(), &st) == 0);
        CHECK(S_ISCHR(st.st_mode));
        CHECK(major(st.st_rdev) == 1);
        CHECK(minor(st.st_rdev) == minorNumber);
      }
      // Nothing else is left there (no temporary file); dump vtu's .pvd and .vtu.series aside.
      for (const std::string folder : {"null", "full"}) {
        for (const auto& entry : fs::directory_iterator(dir.file(folder))) {
          const std::string name = entry.path().filename().string();
          INFO(folder << "/" << name);
          CHECK((name == w.file || name == "out.pvd" || name == "out.vtu.series"));
        }
      }
    }
  }
}

TEST_CASE("every writer names a read-only folder, and a script then exits 1", "[output]") {
  for (const Writer& w : kWriters) {
    DYNAMIC_SECTION(w.name) {
      TempDir dir;
      fs::create_directories(dir.file("ro"));
      fs::permissions(dir.file("ro"), fs::perms::owner_read | fs::perms::owner_exec |
                                          fs::perms::group_read | fs::perms::group_exec |
                                          fs::perms::others_read | fs::perms::others_exec);
      const std::string path = dir.file("ro") + "/" + w.file;
      sphtest::RunOptions options;
      options.input = scriptFor(w, dir.file("ro"));
      options.dir = dir.path();
      options.withoutRootPowers = true;  // root writes anywhere otherwise
      const sphtest::RunResult r =
          sphtest::runProgram(sphtest::sphBinary(), {"-log", "none"}, options);
      if (r.status == 126) {
        WARN("skipped: " << r.err);
        return;
      }
      CHECK(r.status == 1);
      const std::string line = r.err.substr(0, r.err.find('\n'));
      CHECK(line.substr(0, line.rfind(" (stdin:")) ==
            fmt::format("ERROR: {}cannot write '{}': Permission denied", w.errorStart, path));
      CHECK(sphtest::countOf(r.err, "ERROR") == 1);
      CHECK(fs::is_empty(dir.file("ro")));
    }
  }
}

TEST_CASE("a closed pipe on standard output stops the script with one ERROR line", "[output]") {
  TempDir dir;
  // Far more output than a pipe holds, after the reader (head) has left.
  const std::string script =
      dir.write("loop.sph",
                "variable i loop 100000\nlabel again\nprint \"line $i of many\"\n"
                "next i\njump SELF again\n");
  const sphtest::RunResult r = sphtest::runProgram(
      "bash", {"-c", "'" + sphtest::sphBinary() + "' -log none -in '" + script +
                         "' | head -c 10 >/dev/null; echo \"status ${PIPESTATUS[0]}\""});
  CHECK(r.out == "status 1\n");
  const std::string line = r.err.substr(0, r.err.find('\n'));
  CHECK(line.substr(0, line.rfind(" (")) ==
        "ERROR: screen: cannot write standard output: Broken pipe");
  CHECK(sphtest::countOf(r.err, "ERROR") == 1);
}
