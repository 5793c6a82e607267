// SIGTERM or SIGINT while a script runs: the run stops after a whole step with an error that
// says so, every output file is complete (no temporary files left), the log is flushed and the
// exit status is 128 + the signal.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "run_binary.h"
#include "text_search.h"

namespace fs = std::filesystem;

namespace {
const char* kLongRun = R"(dimension 2
boundary f f p
lattice sq 0.001
region box block -10 50 -10 50 -0.5 0.5
region fluid block 0 30 0 30 INF INF
create_box 1 box
create_atoms 1 region fluid
mass 1 1e-3
set group all density 1000
pair_style sph wendland 0.0013 artVisc 0.1 0 20 1e-8
pair_coeff * *
fix eos all sph/pressure Tait 5.7e4 1000 7
fix rho all sph/density/continuity
fix nve all nve/sph
timestep 1e-6
thermo 100
dump d all vtu 20 out/d_*.vtu
run 100000000
)";

// Starts sph -in script.sph -log log.txt in `dir`, waits until out/d.pvd exists, sends
// `signal`, and returns the exit status (128 + N when it died of signal N).
int interruptedRun(const sphtest::TempDir& dir, int signal) {
  dir.write("script.sph", kLongRun);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (chdir(dir.path().c_str()) != 0) _exit(127);
    const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, STDOUT_FILENO), dup2(err, STDERR_FILENO);
    const std::string binary = sphtest::sphBinary();
    execl(binary.c_str(), binary.c_str(), "-in", "script.sph", "-log", "log.txt",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(fs::path(dir.path()) / "out" / "d.pvd") &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a few more dumps
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Every file in out/ is a complete .vtu named in the .pvd, or the .pvd / .series itself.
void checkOutputComplete(const sphtest::TempDir& dir) {
  const std::string pvd = dir.read("out/d.pvd");
  CHECK(pvd.find("</VTKFile>") != std::string::npos);
  size_t vtus = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(dir.path()) / "out")) {
    const std::string name = entry.path().filename().string();
    INFO(name);
    CHECK(name.find(".tmp") == std::string::npos);
    if (entry.path().extension() != ".vtu") continue;
    ++vtus;
    CHECK(pvd.find("\"" + name + "\"") != std::string::npos);
    const std::string text = dir.read("out/" + name);
    CHECK(text.size() > 100);
    CHECK(text.substr(text.size() - 12).find("</VTKFile>") != std::string::npos);
  }
  CHECK(vtus >= 2);
}
}  // namespace

TEST_CASE("cli: SIGTERM during a script's run stops it cleanly with status 143", "[cli]") {
  sphtest::TempDir dir;
  CHECK(interruptedRun(dir, SIGTERM) == 128 + SIGTERM);
  const std::string err = dir.read("stderr.txt");
  INFO(err);
  CHECK(sphtest::searchPattern(err,
                               "^ERROR: run: interrupted \\(SIGTERM\\) after [0-9]+ "
                               "of 100000000 steps; the state is that of step "
                               "[0-9]+ \\(script.sph:18\\)\n$"));
  // The log is flushed up to the error.
  const std::string log = dir.read("log.txt");
  CHECK(log.find("ERROR: run: interrupted (SIGTERM)") != std::string::npos);
  checkOutputComplete(dir);
}

TEST_CASE("cli: SIGINT (Ctrl-C) during a script's run stops it cleanly with status 130", "[cli]") {
  sphtest::TempDir dir;
  CHECK(interruptedRun(dir, SIGINT) == 128 + SIGINT);
  const std::string err = dir.read("stderr.txt");
  INFO(err);
  CHECK(err.find("ERROR: run: interrupted (Ctrl-C) after ") == 0);
  checkOutputComplete(dir);
}
