// Drives the real sph on a pseudo-terminal through tmux: the prompt, TAB completion, errors
// that leave the state untouched, `&` continuation, Ctrl-C, history and leaving the shell.
// Every wait polls the screen with a deadline instead of sleeping for a fixed time.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/version.h"
#include "shell/run_binary.h"

using sphtest::RunOptions;
using sphtest::runProgram;
using sphtest::RunResult;
using sphtest::TempDir;

namespace {

constexpr double kTimeoutSeconds = 10.0;
constexpr int kWidth = 160;  // wide enough that no line of these tests wraps
constexpr int kHeight = 50;  // tall enough that nothing scrolls away

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// One private tmux server (its own socket, no configuration file) running sph in one pane
// that stays visible after sph exits, so its exit status can be read.
class TmuxSph {
 public:
  // Starts sph in `dir` with HOME=dir (and without SPH_HISTORY, unless given).
  explicit TmuxSph(const TempDir& dir, const std::string& historyOverride = "")
      : socket_("sphtest-" + std::to_string(getpid()) + "-" + std::to_string(++serial_)) {
    std::vector<std::string> command{"env", "-u", "SPH_HISTORY", "HOME=" + dir.path()};
    if (!historyOverride.empty()) command.push_back("SPH_HISTORY=" + historyOverride);
    command.push_back(sphtest::sphBinary());
    // One tmux invocation: the options first, so they hold from the pane's start.
    std::vector<std::string> args{"start-server", ";"};
    args.insert(args.end(), {"set-option", "-g", "remain-on-exit", "on", ";"});
    args.insert(args.end(), {"set-option", "-g", "status", "off", ";"});
    args.insert(args.end(), {"new-session", "-d", "-s", "sph", "-x", std::to_string(kWidth), "-y",
                             std::to_string(kHeight), "-c", dir.path(), "--"});
    args.insert(args.end(), command.begin(), command.end());
    const RunResult r = tmux(args);
    started_ = r.status == 0;
    INFO("tmux failed to start (status " << r.status << "): " << r.err);
    REQUIRE(started_);  // no tmux is a failure, not a skip: scripts/setup installs it
    socketPath_ = pane("#{socket_path}");
    const std::string pid = pane("#{pane_pid}");
    const bool pidOk = !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos;
    if (!pidOk) stop();  // the destructor does not run when the constructor throws
    INFO("pane pid: '" << pid << "'");
    REQUIRE(pidOk);
    pid_ = static_cast<pid_t>(std::stol(pid));
  }

  ~TmuxSph() { stop(); }

  TmuxSph(const TmuxSph&) = delete;
  TmuxSph& operator=(const TmuxSph&) = delete;

  // Types `text` literally (no key names).
  void type(const std::string& text) { keys({"-l", "--", text}); }
  // Sends key names: Enter, Tab, C-c, C-d, Up ...
  void press(const std::string& key) { keys({key}); }

  std::string screen() {
    const RunResult r = tmux({"capture-pane", "-p", "-t", "sph"});
    return r.out;
  }
  std::vector<std::string> lines() { return splitLines(screen()); }

  // The last line on the screen that is not empty ("" when none).
  std::string lastLine() {
    const auto all = lines();
    for (auto it = all.rbegin(); it != all.rend(); ++it) {
      if (!it->empty()) return *it;
    }
    return "";
  }

  // "#{...}" formats about the pane, e.g. "#{cursor_x}".
  std::string pane(const std::string& format) {
    std::string out = tmux({"display-message", "-p", "-t", "sph", format}).out;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  }

  // Polls until `done` holds for the screen lines; false after the timeout.
  bool waitFor(const std::function<bool(const std::vector<std::string>&)>& done,
               double seconds = kTimeoutSeconds) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(seconds * 1000));
    while (true) {
      if (done(lines())) return true;
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  // Number of screen lines that are exactly `line` (trailing blanks ignored).
  size_t countLines(const std::string& line) {
    size_t n = 0;
    for (const auto& l : lines()) n += l == line;
    return n;
  }
  // Lines that start with the prompt: every line typed at it, and the empty one waiting.
  static size_t promptsIn(const std::vector<std::string>& lines) {
    size_t n = 0;
    for (const auto& l : lines) n += l.rfind("sph>", 0) == 0;
    return n;
  }
  static std::string lastIn(const std::vector<std::string>& lines) {
    for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
      if (!it->empty()) return *it;
    }
    return "";
  }

  // Waits for a fresh empty prompt on the last line, with the cursor right after it, and
  // `prompts` prompt lines on the screen in all.
  bool waitForPrompt(size_t prompts) {
    const bool seen = waitFor([&](const std::vector<std::string>& l) {
      return promptsIn(l) == prompts && lastIn(l) == "sph>";
    });
    return seen &&
           waitFor([&](const std::vector<std::string>&) { return pane("#{cursor_x}") == "5"; });
  }

  // Types `line` and Enter at the prompt, and waits for the next prompt.
  bool command(const std::string& line) {
    const size_t before = promptsIn(lines());
    type(line);
    press("Enter");
    return waitForPrompt(before + 1);
  }

  // Waits until sph has exited; its exit status (128 + N for signal N), or -1 on a timeout.
  //
  // tmux 3.3a now and then misses the SIGCHLD of a pane's process: the process stays a zombie
  // and #{pane_dead_status} stays empty. So the status comes from tmux when it has it, else
  // from the zombie's exit code in /proc/PID/stat.
  int waitForExit() {
    int status = -1;
    waitFor([&](const std::vector<std::string>&) {
      const std::string s = pane("#{pane_dead_status}");
      if (!s.empty()) {
        status = std::stoi(s);
        return true;
      }
      const std::string signal = pane("#{pane_dead_signal}");
      if (!signal.empty()) {
        status = 128 + std::stoi(signal);
        return true;
      }
      const std::optional<int> zombie = zombieStatus(pid_);
      if (zombie) status = *zombie;
      return zombie.has_value();
    });
    return status;
  }

 private:
  RunResult tmux(std::vector<std::string> args) {
    args.insert(args.begin(), {"-L", socket_, "-f", "/dev/null"});
    RunOptions options;
    options.timeoutSeconds = kTimeoutSeconds;
    return runProgram("tmux", args, options);
  }
  // Kills the server and removes its socket (tmux leaves it behind).
  void stop() {
    if (!started_) return;
    started_ = false;
    tmux({"kill-server"});
    if (socketPath_.rfind("/", 0) == 0 && socketPath_.find("/sphtest-") != std::string::npos) {
      ::unlink(socketPath_.c_str());
    }
  }
  void keys(const std::vector<std::string>& what) {
    std::vector<std::string> args{"send-keys", "-t", "sph"};
    args.insert(args.end(), what.begin(), what.end());
    const RunResult r = tmux(args);
    INFO("tmux send-keys: " << r.err);
    REQUIRE(r.status == 0);
  }

  // The exit status of process `pid` when it is a zombie (exited, not yet reaped), from field
  // 52 (exit_code, in waitpid's encoding) of /proc/PID/stat; nothing while it runs.
  static std::optional<int> zombieStatus(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat;
    if (!in || !std::getline(in, stat)) return std::nullopt;
    const size_t close = stat.rfind(')');  // the command name may hold blanks and ')'
    if (close == std::string::npos) return std::nullopt;
    std::istringstream fields(stat.substr(close + 1));
    std::vector<std::string> rest;  // rest[k] is field k + 3
    for (std::string f; fields >> f;) rest.push_back(f);
    if (rest.size() < 50 || rest[0] != "Z") return std::nullopt;
    const int code = std::stoi(rest[49]);
    if (WIFEXITED(code)) return WEXITSTATUS(code);
    if (WIFSIGNALED(code)) return 128 + WTERMSIG(code);
    return std::nullopt;
  }

  static inline int serial_ = 0;
  std::string socket_;
  std::string socketPath_;
  bool started_ = false;
  pid_t pid_ = 0;
};

// Shows the screen when a check fails.
#define SCREEN_INFO(t) INFO("screen:\n" << (t).screen())

}  // namespace

TEST_CASE("interactive: the prompt appears", "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  SCREEN_INFO(t);
  CHECK(t.lines().at(0).rfind(std::string("sph ") + sph::kVersion + ": ", 0) == 0);  // the banner
  CHECK(t.pane("#{pane_dead}") == "0");
  REQUIRE(t.command("print \"hello\""));
  CHECK(t.countLines("hello") == 1);
  CHECK(t.countLines("sph> print \"hello\"") == 1);
}

TEST_CASE("interactive: TAB completes commands and styles", "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  t.type("pair_sty");
  REQUIRE(t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> pair_sty"; }));
  t.press("Tab");
  // The command is completed and a blank added: the cursor stands after "pair_style ".
  const bool completed = t.waitFor([&](const auto& l) {
    return TmuxSph::lastIn(l) == "sph> pair_style" &&
           t.pane("#{cursor_x}") == std::to_string(std::string("sph> pair_style ").size());
  });
  SCREEN_INFO(t);
  CHECK(completed);
  t.type("sph/h");
  t.press("Tab");
  const bool style = t.waitFor([&](const auto& l) {
    return TmuxSph::lastIn(l) == "sph> pair_style sph/heatconduction" &&
           t.pane("#{cursor_x}") ==
               std::to_string(std::string("sph> pair_style sph/heatconduction ").size());
  });
  CHECK(style);
  // The completed line runs.
  REQUIRE(t.command(""));
  REQUIRE(t.command("pair_style sph wendland 0.001"));
  REQUIRE(t.command("info pairs"));
  CHECK(t.countLines("pair style: sph, kernel wendland, h = 0.001 m (support 0.002 m)") == 1);
}

TEST_CASE("interactive: TAB completes thermo keywords, dump fields and file names",
          "[interactive]") {
  TempDir dir;
  dir.write("scene.data", "LAMMPS data file\n");
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  t.type("thermo_style custom ste");
  REQUIRE(t.waitFor(
      [](const auto& l) { return TmuxSph::lastIn(l) == "sph> thermo_style custom ste"; }));
  t.press("Tab");
  t.type("rhoma");
  t.press("Tab");
  const bool thermo = t.waitFor([&](const auto& l) {
    return TmuxSph::lastIn(l) == "sph> thermo_style custom step rhomax" &&
           t.pane("#{cursor_x}") ==
               std::to_string(std::string("sph> thermo_style custom step rhomax ").size());
  });
  SCREEN_INFO(t);
  CHECK(thermo);
  t.press("C-u");
  t.type("dump d all custom 10 out.txt id dens");
  t.press("Tab");
  const bool field = t.waitFor([&](const auto& l) {
    return TmuxSph::lastIn(l) == "sph> dump d all custom 10 out.txt id density";
  });
  CHECK(field);
  t.press("C-u");
  t.type("read_data sce");
  t.press("Tab");
  const bool file =
      t.waitFor([&](const auto& l) { return TmuxSph::lastIn(l) == "sph> read_data scene.data"; });
  CHECK(file);
}

TEST_CASE("interactive: TAB completes group, region and compute IDs where a command takes one",
          "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  REQUIRE(t.command("region tank block 0 1 0 1 0 1 units box"));
  REQUIRE(t.command("create_box 1 tank"));
  REQUIRE(t.command("group fluid region tank"));
  REQUIRE(t.command("compute rhomax all reduce max rho"));
  for (const auto& [typed, completed] :
       {std::pair<std::string, std::string>{"delete_atoms group fl", "delete_atoms group fluid"},
        {"region both union 2 ta", "region both union 2 tank"},
        {"uncompute rh", "uncompute rhomax"}}) {
    INFO(typed);
    t.type(typed);
    t.press("Tab");
    const bool done =
        t.waitFor([&](const auto& l) { return TmuxSph::lastIn(l) == "sph> " + completed; });
    SCREEN_INFO(t);
    CHECK(done);
    t.press("C-u");
  }
}

TEST_CASE("interactive: TAB completes variable names after v_", "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  REQUIRE(t.command("variable hh equal 2"));
  t.type("print $(v_h");
  REQUIRE(t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> print $(v_h"; }));
  t.press("Tab");
  const bool completed = t.waitFor([](const auto& l) {
    const std::string last = TmuxSph::lastIn(l);
    return last.rfind("sph> print $(v_hh", 0) == 0;
  });
  SCREEN_INFO(t);
  CHECK(completed);
  CHECK(t.lastLine() == "sph> print $(v_hh");
  const size_t prompts = TmuxSph::promptsIn(t.lines());
  t.type("*3)");
  t.press("Enter");
  REQUIRE(t.waitForPrompt(prompts + 1));
  CHECK(t.countLines("6") == 1);
}

TEST_CASE("interactive: TAB completes variable names after ${ and closes the brace",
          "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  REQUIRE(t.command("variable depth equal 7"));
  t.type("print ${de");
  REQUIRE(t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> print ${de"; }));
  t.press("Tab");
  const bool completed = t.waitFor(
      [](const auto& l) { return TmuxSph::lastIn(l).rfind("sph> print ${depth}", 0) == 0; });
  SCREEN_INFO(t);
  CHECK(completed);
  const size_t prompts = TmuxSph::promptsIn(t.lines());
  t.press("Enter");
  REQUIRE(t.waitForPrompt(prompts + 1));
  CHECK(t.countLines("7") == 1);
}

TEST_CASE("interactive: an error prints with a caret, the prompt returns, state is untouched",
          "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  REQUIRE(t.command("pair_style sph wendland 0.001"));
  REQUIRE(t.command("info pairs"));
  const std::string good = "pair style: sph, kernel wendland, h = 0.001 m (support 0.002 m)";
  CHECK(t.countLines(good) == 1);

  const std::string bad = "pair_style sph wendland -1";
  REQUIRE(t.command(bad));
  SCREEN_INFO(t);
  // No FILE:LINE at the terminal: the line is right above.
  CHECK(t.countLines(
            "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), "
            "got '-1'") == 1);
  CHECK(t.countLines("  " + bad) == 1);
  CHECK(t.countLines("  " + std::string(bad.find("-1"), ' ') + "^^") == 1);
  CHECK(t.pane("#{pane_dead}") == "0");

  REQUIRE(t.command("info pairs"));
  CHECK(t.countLines(good) == 2);  // the bad pair_style changed nothing
  REQUIRE(t.command("print ok"));
  CHECK(t.countLines("ok") == 1);

  // An unknown command at the terminal suggests the nearest one, too.
  REQUIRE(t.command("pair_styel"));
  CHECK(t.countLines("ERROR: unknown command 'pair_styel' (did you mean 'pair_style'?)") == 1);
}

TEST_CASE("interactive: & continues a command on the next line", "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  t.type("print &");
  t.press("Enter");
  const bool continuation = t.waitFor(
      [&](const auto& l) { return TmuxSph::lastIn(l) == "...>" && t.pane("#{cursor_x}") == "5"; });
  SCREEN_INFO(t);
  REQUIRE(continuation);
  t.type("\"joined text\"");
  t.press("Enter");
  REQUIRE(t.waitForPrompt(2));
  CHECK(t.countLines("...> \"joined text\"") == 1);
  CHECK(t.countLines("joined text") == 1);
}

TEST_CASE("interactive: Ctrl-C clears the typed line and gives a fresh prompt", "[interactive]") {
  TempDir dir;
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  t.type("print notrun");
  REQUIRE(t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> print notrun"; }));
  t.press("C-c");
  const bool fresh = t.waitForPrompt(2);
  SCREEN_INFO(t);
  REQUIRE(fresh);
  CHECK(t.pane("#{pane_dead}") == "0");
  REQUIRE(t.command("print alive"));
  CHECK(t.countLines("alive") == 1);
  // What was typed before Ctrl-C neither ran nor stuck to the next line.
  const std::string all = t.screen();
  CHECK(all.find("\nnotrun") == std::string::npos);
  CHECK(all.find("notrunprint") == std::string::npos);
  CHECK(t.countLines("sph> print alive") == 1);
}

TEST_CASE("interactive: history is kept in ~/.sph_history and recalled with Up", "[interactive]") {
  TempDir dir;
  {
    TmuxSph t(dir);
    REQUIRE(t.waitForPrompt(1));
    REQUIRE(t.command("print first"));
    REQUIRE(t.command("print second"));
    t.press("C-d");
    const int status = t.waitForExit();
    SCREEN_INFO(t);
    CHECK(status == 0);
  }
  REQUIRE(dir.exists(".sph_history"));
  const std::string history = dir.read(".sph_history");
  INFO("history file:\n" << history);
  const size_t first = history.find("print first\n");
  const size_t second = history.find("print second\n");
  CHECK(first != std::string::npos);
  CHECK(second != std::string::npos);
  CHECK(first < second);

  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  t.press("Up");
  const bool recalled =
      t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> print second"; });
  SCREEN_INFO(t);
  CHECK(recalled);
  t.press("Up");
  CHECK(t.waitFor([](const auto& l) { return TmuxSph::lastIn(l) == "sph> print first"; }));
  t.press("Enter");
  REQUIRE(t.waitForPrompt(2));
  CHECK(t.countLines("first") == 1);
}

TEST_CASE("interactive: SPH_HISTORY overrides the history file", "[interactive]") {
  TempDir dir;
  const std::string path = dir.file("elsewhere.hist");
  {
    TmuxSph t(dir, path);
    REQUIRE(t.waitForPrompt(1));
    REQUIRE(t.command("print kept"));
    t.type("quit");
    t.press("Enter");
    CHECK(t.waitForExit() == 0);
  }
  CHECK(dir.read("elsewhere.hist").find("print kept\n") != std::string::npos);
  CHECK_FALSE(dir.exists(".sph_history"));
}

TEST_CASE("interactive: quit ends sph with its status", "[interactive]") {
  TempDir dir;
  SECTION("quit") {
    TmuxSph t(dir);
    REQUIRE(t.waitForPrompt(1));
    t.type("quit");
    t.press("Enter");
    const int status = t.waitForExit();
    SCREEN_INFO(t);
    CHECK(status == 0);
  }
  SECTION("quit 4") {
    TmuxSph t(dir);
    REQUIRE(t.waitForPrompt(1));
    t.type("quit 4");
    t.press("Enter");
    const int status = t.waitForExit();
    SCREEN_INFO(t);
    CHECK(status == 4);
  }
  SECTION("Ctrl-D") {
    TmuxSph t(dir);
    REQUIRE(t.waitForPrompt(1));
    t.press("C-d");
    CHECK(t.waitForExit() == 0);
  }
}

TEST_CASE("interactive: Ctrl-C during a run stops it after a step and the prompt returns",
          "[interactive]") {
  TempDir dir;
  dir.write("scene.sph",
            "dimension 2\nboundary f f p\natom_style sph\nlattice sq 0.001 origin 0.5 0.5 0\n"
            "region box block -4 64 -4 64 -0.5 0.5\ncreate_box 1 box\n"
            "region water block 0 60 0 60 INF INF\ncreate_atoms 1 region water\n"
            "pair_style sph wendland 0.0013\npair_coeff * *\nset group all mass auto 1000\n"
            "fix eos all sph/pressure Tait 1.12e5 1000 7\nfix move all nve/sph\n"
            "timestep 1e-6\nthermo 0\n");
  TmuxSph t(dir);
  REQUIRE(t.waitForPrompt(1));
  REQUIRE(t.command("include scene.sph"));
  t.type("run 100000000");
  t.press("Enter");
  // Wait until the run has started (its set-up line), then interrupt it.
  REQUIRE(t.waitFor([](const auto& l) {
    for (const auto& line : l) {
      if (line.rfind("Setting up run", 0) == 0) return true;
    }
    return false;
  }));
  t.press("C-c");
  const bool back = t.waitForPrompt(3);
  SCREEN_INFO(t);
  REQUIRE(back);
  const std::string all = t.screen();
  CHECK(all.find("ERROR: run: interrupted (Ctrl-C) after ") != std::string::npos);
  REQUIRE(t.command("print $(step>0)"));
  CHECK(t.countLines("1") == 1);
}
