// The thread budget of a run: how many threads it takes beside other processes, and that a run
// beside busy processes drops to the CPUs left with the same results as on one thread.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>
#include <thread>
#include <vector>

#include "run/thread_budget.h"
#include "shell/run_binary.h"

using sph::ThreadBudget;

TEST_CASE("the thread budget takes the CPUs other processes leave", "[run]") {
  CHECK(ThreadBudget::choose(2, 2, 0.0) == 2);
  CHECK(ThreadBudget::choose(2, 2, 0.4) == 2);  // a quiet machine
  CHECK(ThreadBudget::choose(8, 4, 0.0) == 8);  // the user's own oversubscription
  CHECK(ThreadBudget::choose(2, 2, 1.0) == 1);  // one other busy process
  CHECK(ThreadBudget::choose(2, 2, 2.0) == 1);  // never fewer than one
  CHECK(ThreadBudget::choose(16, 16, 3.2) == 13);
  CHECK(ThreadBudget::choose(4, 16, 3.2) == 4);  // never more than asked
}

namespace {
// A 2D patch that runs for about a second on a loaded machine (five of the budget's load
// samples at least), printing its state. Built with AddressSanitizer the same steps take
// twenty times as long, and the busy processes would hold the CPUs for all of it: there a
// fifth of the steps lasts long enough.
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kSteps = "300";
#else
constexpr const char* kSteps = "1500";
#endif
const std::string kScript =
    "dimension 2\nunits si\natom_style sph\nboundary f f p\nlattice sq 0.001\n"
    "region box block -5 65 -5 65 -0.5 0.5\ncreate_box 1 box\n"
    "region fill block 0 60 0 60 INF INF\ncreate_atoms 1 region fill\nmass * 1e-6\n"
    "set group all density 1000\npair_style sph wendland 0.0013 artVisc 0.1 0 20 1e-8\n"
    "pair_coeff * *\nfix eos all sph/pressure Tait 5.7e4 1000 7\n"
    "fix rho all sph/density/continuity\nfix nve all nve/sph\n"
    "fix g all gravity 9.81 vector 0 -1 0\ntimestep 1e-5\n"
    "variable rhomax equal reduce(max,all,rho)\nthermo 100\nthermo_style custom step ke v_rhomax\n"
    "thermo_modify format float %.17g\nrun " +
    std::string(kSteps) + "\n";

// The thermo lines of a run's output.
std::string thermo(const std::string& out) {
  std::string lines;
  size_t at = 0;
  while (at < out.size()) {
    const size_t end = out.find('\n', at);
    const std::string line = out.substr(at, end - at);
    if (!line.empty() && line[0] == ' ') lines += line + "\n";
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return lines;
}
}  // namespace

TEST_CASE("a run beside busy processes takes fewer threads, with the same results", "[run]") {
  const unsigned cpus = std::max(2u, std::thread::hardware_concurrency());
  sphtest::TempDir dir;
  const sphtest::RunResult alone = sphtest::runSph({"-log", "none"}, kScript, dir.path());
  REQUIRE(alone.status == 0);
  // One spinning process per CPU.
  std::vector<pid_t> busy;
  for (unsigned k = 0; k < cpus; ++k) {
    const pid_t pid = fork();
    if (pid == 0) {
      volatile unsigned long spin = 0;
      while (true) spin = spin + 1;
    }
    busy.push_back(pid);
  }
  sphtest::RunOptions options;
  options.input = kScript;
  options.dir = dir.path();
  options.env = {{"OMP_NUM_THREADS", std::to_string(cpus)}};
  options.timeoutSeconds = 300;
  const sphtest::RunResult shared =
      sphtest::runProgram(sphtest::sphBinary(), {"-log", "none"}, options);
  for (const pid_t pid : busy) kill(pid, SIGKILL);
  for (const pid_t pid : busy) waitpid(pid, nullptr, 0);
  REQUIRE(shared.status == 0);
  INFO(shared.out);
  CHECK(shared.out.find("Other processes were using the CPUs: ") != std::string::npos);
  CHECK(shared.out.find(" steps ran on fewer than " + std::to_string(cpus) +
                        " threads (down to ") != std::string::npos);
  CHECK(thermo(alone.out).size() > 100);
  CHECK(thermo(shared.out) == thermo(alone.out));
}

TEST_CASE("a scene of too few particles per thread runs on fewer threads", "[run]") {
  sphtest::TempDir dir;
  // 21 x 21 = 441 particles: fewer than 800 for a second thread.
  std::string script = kScript;
  script.replace(script.find("region fill block 0 60 0 60"), 27, "region fill block 0 20 0 20");
  script.replace(script.find("run " + std::string(kSteps)), 4 + std::string(kSteps).size(),
                 "run 200");
  sphtest::RunOptions options;
  options.input = script;
  options.dir = dir.path();
  options.env = {{"OMP_NUM_THREADS", "2"}};
  const sphtest::RunResult small =
      sphtest::runProgram(sphtest::sphBinary(), {"-log", "none"}, options);
  REQUIRE(small.status == 0);
  INFO(small.out);
  CHECK(small.out.find("Setting up run: 441 particles") != std::string::npos);
  CHECK(small.out.find("2 OpenMP threads (at most 1 for these particles: 800 each at least)") !=
        std::string::npos);
  // The same bits as on one thread, as always.
  options.env = {{"OMP_NUM_THREADS", "1"}};
  const sphtest::RunResult one =
      sphtest::runProgram(sphtest::sphBinary(), {"-log", "none"}, options);
  REQUIRE(one.status == 0);
  CHECK(thermo(small.out) == thermo(one.out));
  CHECK(thermo(one.out).size() > 30);
}
