// Requests far beyond the machine are refused before anything is allocated, with the need and
// what the machine has; a run whose clock or step counter cannot hold is refused before it
// starts; a long create_atoms stops at a signal. Each changes nothing, and the shell goes on.
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "app/state_description.h"
#include "core/interrupt.h"
#include "core/memory_budget.h"
#include "particles/particles.h"
#include "test_session.h"

namespace fs = std::filesystem;
using sph::test::TestSession;

namespace {
const std::string kBox =
    "dimension 2\nunits si\natom_style sph\nboundary f f p\n"
    "region box block 0 1 0 1 -0.5 0.5 units box\ncreate_box 1 box\n";

std::string stateOf(TestSession& t) {
  return sph::describeState(t.session().system(), t.session().variables());
}

// The message of a memory refusal after `start`: "... about X GB of memory; this machine has
// Y GB available (MemAvailable)" (or the cgroup's limit).
void checkMemoryMessage(const std::string& error, const std::string& start) {
  INFO(error);
  CHECK(error.rfind(start, 0) == 0);
  const auto available = sph::availableMemory();
  REQUIRE(available);
  CHECK(error.find(" of memory; this machine has " + sph::bytesText(available->bytes) +
                   " available (" + available->source + ")") != std::string::npos);
}

// A file of `bytes` that takes no disk: `head` at its start, a hole after it.
void sparseFile(const fs::path& path, const std::string& head, off_t bytes) {
  std::ofstream(path, std::ios::binary) << head;
  REQUIRE(::truncate(path.c_str(), bytes) == 0);
}
}  // namespace

TEST_CASE("create_atoms random beyond the machine's memory is refused at once", "[commands]") {
  TestSession t;
  REQUIRE_FALSE(t.run(kBox));
  const std::string before = stateOf(t);
  const auto start = std::chrono::steady_clock::now();
  const std::string error = t.errorOf("create_atoms 1 random 900000000 1 NULL");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // 900 million particles: the points (24 B) and the 2D store, far beyond 24 GB.
  const double need =
      9e8 * (sizeof(sph::Vec3) + static_cast<double>(sph::Particles::bytesPerParticle(2)));
  checkMemoryMessage(error, "ERROR: create_atoms: 900000000 particles need about " +
                                sph::bytesText(need) + " of memory");
  CHECK(seconds < 1.0);
  CHECK(stateOf(t) == before);
  // The shell goes on.
  REQUIRE(t.errorOf("create_atoms 1 random 100 1 NULL") == "");
  CHECK(t.session().system().particles.owned() == 100);
}

TEST_CASE("create_atoms on a lattice beyond the machine's memory is refused", "[commands]") {
  TestSession t;
  // 30000 x 30000 lattice points in the box: 900 million, within the 1e9 points it looks at.
  REQUIRE_FALSE(t.run(kBox + "lattice sq 3.3333333e-5\n"));
  const std::string before = stateOf(t);
  const std::string error = t.errorOf("create_atoms 1 box");
  checkMemoryMessage(error, "ERROR: create_atoms: 9");
  CHECK(error.find(" particles need about ") != std::string::npos);
  // A region's points are counted (without storing them) before it is refused: a square
  // whose points need about twice the memory there is (counting a billion takes a while).
  const auto available = sph::availableMemory();
  REQUIRE(available);
  const double perPoint =
      2.0 * sizeof(sph::Vec3) + static_cast<double>(sph::Particles::bytesPerParticle(2));
  const double side = std::min(0.9, std::sqrt(2.0 * available->bytes / perPoint / 9e8));
  const auto points = static_cast<long>(std::floor(side / 3.3333333e-5)) + 1;  // per row
  REQUIRE_FALSE(t.run(fmt::format("region most block 0 {} 0 {} INF INF units box\n", side, side)));
  const std::string withRegion = stateOf(t);
  const std::string regionError = t.errorOf("create_atoms 1 region most");
  checkMemoryMessage(regionError,
                     fmt::format("ERROR: create_atoms: {} particles need about ", points * points));
  CHECK(stateOf(t) == withRegion);
  CHECK(withRegion != before);
}

TEST_CASE("read_data and read_restart refuse files whose particles would not fit", "[commands]") {
  const fs::path dir = fs::temp_directory_path() / "sph_test_resource_limits";
  fs::create_directories(dir);
  const fs::path data = dir / "huge.data", restart = dir / "huge.restart";
  // 200 GB of a hole behind the header: room for its 900 million atoms.
  sparseFile(data, "title\n\n900000000 atoms\n1 atom types\n0 1 xlo xhi\n", 200'000'000'000);
  sparseFile(restart, "SPHRSTRT", 20'000'000'000);
  TestSession t;
  REQUIRE_FALSE(t.run("dimension 2\nboundary f f p\n"));
  const std::string before = stateOf(t);
  checkMemoryMessage(t.errorOf("read_data " + data.string()),
                     "ERROR: read_data: " + data.string() + ": 900000000 atoms need about ");
  checkMemoryMessage(
      t.errorOf("read_restart " + restart.string()),
      "ERROR: read_restart: reading '" + restart.string() + "' (20.0 GB) needs about ");
  CHECK(stateOf(t) == before);
  fs::remove_all(dir);
}

TEST_CASE("create_atoms stops at a signal and creates nothing", "[commands]") {
  TestSession t;
  REQUIRE_FALSE(t.run(kBox));
  const std::string before = stateOf(t);
  sph::interruptSignal = 15;  // SIGTERM
  sph::interruptRequested = true;
  std::string error;
  try {
    t.session().interpreter().executeLine("create_atoms 1 random 1000000 1 NULL");
  } catch (const sph::LocatedError& e) {
    error = e.what();
  }
  sph::interruptSignal = 0;
  CHECK(error.substr(0, error.find('\n')) ==
        "ERROR: create_atoms: interrupted (SIGTERM); no particles were created");
  CHECK_FALSE(sph::interruptRequested);
  CHECK(stateOf(t) == before);
}

TEST_CASE("read_data stops at a signal and reads nothing", "[commands]") {
  const fs::path file = fs::temp_directory_path() / "sph_test_resource_limits_signal.data";
  std::ofstream(file) << "title\n" << std::string(100000, '\n');  // long enough to be checked
  TestSession t;
  REQUIRE_FALSE(t.run("dimension 2\nboundary f f p\n"));
  const std::string before = stateOf(t);
  sph::interruptSignal = 2;  // SIGINT
  sph::interruptRequested = true;
  std::string error;
  try {
    t.session().interpreter().executeLine("read_data " + file.string());
  } catch (const sph::LocatedError& e) {
    error = e.what();
  }
  sph::interruptSignal = 0;
  CHECK(error.substr(0, error.find('\n')) ==
        "ERROR: read_data: interrupted (Ctrl-C) while reading '" + file.string() +
            "'; nothing was read");
  CHECK_FALSE(sph::interruptRequested);
  CHECK(stateOf(t) == before);
  fs::remove(file);
}

TEST_CASE("a run whose time or step count cannot be held is refused before it starts",
          "[commands]") {
  const std::string scene =
      "dimension 2\nunits si\natom_style sph\nboundary f f p\nlattice sq 0.001\n"
      "region box block -5 15 -5 15 -0.5 0.5\ncreate_box 1 box\n"
      "region fill block 0 4 0 4 INF INF\ncreate_atoms 1 region fill\nmass * 1e-6\n"
      "set group all density 1000\npair_style sph wendland 0.0013 artVisc 0.1 0 20 1e-8\n"
      "pair_coeff * *\nfix eos all sph/pressure Tait 5.7e4 1000 7\nfix nve all nve/sph\n"
      "thermo 0\ntimestep 1e-5\nrun 1\n";
  TestSession t;
  REQUIRE_FALSE(t.run(scene));
  const std::string before = stateOf(t);
  REQUIRE(t.errorOf("timestep 1e308") == "");
  CHECK(t.errorOf("run 10") ==
        "ERROR: run: expected a run that ends at a finite time, got t = 1e-05 s + 10 steps of "
        "dt = 1e+308 s (in.test:1)");
  REQUIRE(t.errorOf("timestep 1e-30") == "");
  CHECK(t.errorOf("run 10") ==
        "ERROR: run: expected a time step that advances t = 1e-05 s, got dt = 1e-30 s (t + dt "
        "== t in double precision) (in.test:1)");
  REQUIRE(t.errorOf("timestep 1e-5") == "");
  const std::string ready = stateOf(t);
  t.session().system().step = std::numeric_limits<std::int64_t>::max() - 5;
  CHECK(t.errorOf("run 10") ==
        "ERROR: run: expected at most 5 steps from step 9223372036854775802 (the step counter "
        "is a 64-bit integer), got '10' (in.test:1)");
  t.session().system().step = 1;
  CHECK(stateOf(t) == ready);
  CHECK(ready != before);  // the time step differs, nothing else
  REQUIRE(t.errorOf("run 2") == "");
  CHECK(t.session().system().step == 3);
}
