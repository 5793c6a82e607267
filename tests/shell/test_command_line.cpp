// Runs the real sph binary with flags, scripts on stdin and -in files, and checks what it
// prints, what it writes and how it exits.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "app/registry.h"
#include "core/communicator.h"
#include "core/version.h"
#include "shell/interpreter.h"
#include "shell/run_binary.h"

using sphtest::countOf;
using sphtest::RunResult;
using sphtest::runSph;
using sphtest::TempDir;

namespace {

// The text sph gives for a bad H of pair_style sph (commands/pair_sph.cpp).
const std::string kBadH =
    "pair_style sph: expected H, the smoothing length in m (a positive number), got ";

// The three rows of a located error: "ERROR: MESSAGE (WHERE)", the line, the caret row
// under `word` in `line`.
std::string locatedError(const std::string& message, const std::string& where,
                         const std::string& line, const std::string& word) {
  const size_t column = line.find(word);
  REQUIRE(column != std::string::npos);
  std::string out = "ERROR: " + message;
  if (!where.empty()) out += " (" + where + ")";
  out += "\n  " + line + "\n  " + std::string(column, ' ') + std::string(word.size(), '^') + "\n";
  return out;
}

// Runs sph and shows everything it printed when a check fails.
#define RUN_SPH(result, args, input, dir)              \
  const RunResult result = runSph(args, input, dir);   \
  INFO("status " << result.status << "\n--- stdout:\n" \
                 << result.out << "--- stderr:\n"      \
                 << result.err << "---");              \
  REQUIRE_FALSE(result.timedOut)

using Args = std::vector<std::string>;

const std::string kLoopScript =
    "variable n index x y z\n"
    "label loop\n"
    "print \"value ${n}\"\n"
    "next n\n"
    "jump SELF loop\n"
    "print \"done\"\n";

}  // namespace

TEST_CASE("cli: a script piped to stdin runs without a prompt", "[cli]") {
  TempDir dir;
  RUN_SPH(r, Args{}, "print \"hello from stdin\"\n# a comment\n\nprint 'second line'\n",
          dir.path());
  CHECK(r.status == 0);
  CHECK(r.out == "hello from stdin\nsecond line\n");
  CHECK(r.out.find("sph> ") == std::string::npos);
  CHECK(r.out.find(std::string("sph ") + sph::kVersion) == std::string::npos);  // no banner
  CHECK(r.err.empty());
}

TEST_CASE("cli: -in FILE runs the file", "[cli]") {
  TempDir dir;
  dir.write("in.good", "print \"one\"\nprint \"two\"\n");
  SECTION("-in") {
    RUN_SPH(r, (Args{"-in", "in.good"}), "print \"from stdin\"\n", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "one\ntwo\n");  // stdin is not read
    CHECK(r.err.empty());
  }
  SECTION("-i") {
    RUN_SPH(r, (Args{"-i", "in.good"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "one\ntwo\n");
  }
  SECTION("a missing -in file") {
    RUN_SPH(r, (Args{"-in", "in.none"}), "", dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == "ERROR: -in: cannot open input file 'in.none': No such file or directory\n");
  }
}

TEST_CASE("cli: the first error in a file stops it with FILE:LINE, the line and a caret", "[cli]") {
  TempDir dir;
  const std::string bad = "pair_style sph wendland 1e-3x";
  dir.write("in.bad", "print \"before\"\n# a comment\n" + bad + "\nprint \"after\"\n");
  RUN_SPH(r, (Args{"-in", "in.bad"}), "", dir.path());
  CHECK(r.status == 1);
  CHECK(r.out == "before\n");
  CHECK(r.err == locatedError(kBadH + "'1e-3x'", "in.bad:3", bad, "1e-3x"));
  // Nothing after the error ran: not on the screen and not in the log.
  CHECK(r.out.find("after") == std::string::npos);
  const std::string log = dir.read("log.sph");
  CHECK(log.find("before") != std::string::npos);
  CHECK(log.find("ERROR: " + kBadH) != std::string::npos);
  CHECK(log.find("after") == std::string::npos);
}

TEST_CASE("cli: an error in a piped script names stdin and its line", "[cli]") {
  TempDir dir;
  RUN_SPH(r, Args{}, "print \"a\"\n\nprint \"b\" screen maybe\nprint \"c\"\n", dir.path());
  CHECK(r.status == 1);
  CHECK(r.out == "a\n");
  CHECK(r.err == locatedError("print: expected yes or no after screen, got 'maybe'", "stdin:3",
                              "print \"b\" screen maybe", "maybe"));
}

TEST_CASE("cli: -var defines an index variable that the script does not override", "[cli]") {
  TempDir dir;
  dir.write("in.loop", kLoopScript);
  SECTION("the script's own values without -var") {
    RUN_SPH(r, (Args{"-in", "in.loop"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "value x\nvalue y\nvalue z\ndone\n");
  }
  SECTION("-var with -in") {
    RUN_SPH(r, (Args{"-var", "n", "a", "b", "-in", "in.loop"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "value a\nvalue b\ndone\n");
    CHECK(r.err.empty());
  }
  SECTION("-v after -in") {
    RUN_SPH(r, (Args{"-in", "in.loop", "-v", "n", "1", "2", "3", "4"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "value 1\nvalue 2\nvalue 3\nvalue 4\ndone\n");
  }
  SECTION("-var with the script on stdin (jump SELF rewinds the pipe)") {
    RUN_SPH(r, (Args{"-var", "n", "a", "b"}), kLoopScript, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "value a\nvalue b\ndone\n");
    CHECK(r.err.empty());
  }
  SECTION("-var with negative numbers (values, not options)") {
    RUN_SPH(r, (Args{"-var", "n", "-1", "-.5", "-2e3", "-in", "in.loop"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "value -1\nvalue -.5\nvalue -2e3\ndone\n");
    CHECK(r.err.empty());
  }
  SECTION("-var without values") {
    RUN_SPH(r, (Args{"-var", "n", "-in", "in.loop"}), "", dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == "ERROR: command line: -var n expects at least one value\n");
  }
}

TEST_CASE("cli: -echo screen echoes each command", "[cli]") {
  TempDir dir;
  const std::string script = "print \"hi\"\nvariable a string b\n";
  SECTION("default: no echo on the screen") {
    RUN_SPH(r, Args{}, script, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "hi\n");
  }
  SECTION("-echo screen") {
    RUN_SPH(r, (Args{"-echo", "screen"}), script, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "print \"hi\"\nhi\nvariable a string b\n");
  }
  SECTION("-e both") {
    RUN_SPH(r, (Args{"-e", "both"}), script, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "print \"hi\"\nhi\nvariable a string b\n");
    CHECK(countOf(dir.read("log.sph"), "print \"hi\"\n") == 1);
  }
  SECTION("-echo none keeps commands out of the log") {
    RUN_SPH(r, (Args{"-echo", "none"}), script, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "hi\n");
    CHECK(dir.read("log.sph") == "hi\n");
  }
  SECTION("a bad mode") {
    RUN_SPH(r, (Args{"-echo", "loud"}), script, dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == "ERROR: command line: -echo expects none, screen, log or both, got 'loud'\n");
  }
}

TEST_CASE("cli: the log file", "[cli]") {
  TempDir dir;
  const std::string script = "print \"logged text\"\n";
  SECTION("default: log.sph in the working directory, with the commands and the output") {
    RUN_SPH(r, Args{}, script, dir.path());
    CHECK(r.status == 0);
    REQUIRE(dir.exists("log.sph"));
    const std::string log = dir.read("log.sph");
    CHECK(log.find("logged text\n") != std::string::npos);
    CHECK(log.find("print \"logged text\"\n") != std::string::npos);  // echo log is the default
  }
  SECTION("-log FILE") {
    RUN_SPH(r, (Args{"-log", "run.log"}), script, dir.path());
    CHECK(r.status == 0);
    REQUIRE(dir.exists("run.log"));
    CHECK(dir.read("run.log").find("logged text\n") != std::string::npos);
    CHECK_FALSE(dir.exists("log.sph"));
  }
  SECTION("-l FILE") {
    RUN_SPH(r, (Args{"-l", "other.log"}), script, dir.path());
    CHECK(r.status == 0);
    CHECK(dir.read("other.log").find("logged text\n") != std::string::npos);
  }
  SECTION("-log none writes no file at all") {
    RUN_SPH(r, (Args{"-log", "none"}), script, dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "logged text\n");
    CHECK_FALSE(dir.exists("log.sph"));
    CHECK(std::filesystem::is_empty(dir.path()));
  }
  SECTION("a log that cannot be opened") {
    RUN_SPH(r, (Args{"-log", "no/such/folder/x.log"}), script, dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == "ERROR: log: cannot write 'no/such/folder/x.log': No such file or directory\n");
  }
}

TEST_CASE("cli: -screen none silences stdout, errors still reach stderr", "[cli]") {
  TempDir dir;
  const std::string script = "print \"quiet\"\npair_style bogus\nprint \"not reached\"\n";
  SECTION("-screen none") {
    RUN_SPH(r, (Args{"-screen", "none"}), script, dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == locatedError("pair_style: unknown pair style 'bogus'", "stdin:2",
                                "pair_style bogus", "bogus"));
    // The log still gets the output.
    CHECK(dir.read("log.sph").find("quiet\n") != std::string::npos);
  }
  SECTION("-sc none") {
    RUN_SPH(r, (Args{"-sc", "none"}), script, dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err.find("ERROR: pair_style: unknown pair style 'bogus' (stdin:2)\n") == 0);
  }
  SECTION("the same script with the screen on prints") {
    RUN_SPH(r, Args{}, script, dir.path());
    CHECK(r.status == 1);
    CHECK(r.out == "quiet\n");
  }
}

TEST_CASE("cli: -h lists every registered command and style", "[cli]") {
  TempDir dir;
  for (const char* flag : {"-h", "--help", "-help"}) {
    RUN_SPH(r, Args{flag}, "print \"not run\"\n", dir.path());
    INFO("flag " << flag);
    CHECK(r.status == 0);
    CHECK(r.out.rfind("usage: sph", 0) == 0);
    CHECK(r.out.find("not run") == std::string::npos);
    CHECK(r.err.empty());
    const auto& all = sph::commandRegistry().all();
    REQUIRE(all.size() >= 10);
    for (const auto& entry : all) {
      INFO(sph::entryKindName(entry.kind) << " '" << entry.name << "'");
      // Each entry is listed on its own row: two spaces, the name, padding, the summary.
      CHECK(r.out.find("\n  " + entry.name + " ") != std::string::npos);
      CHECK(r.out.find(entry.summary + "\n") != std::string::npos);
    }
    CHECK(r.out.find("\npair styles:\n") != std::string::npos);
    CHECK_FALSE(dir.exists("log.sph"));
  }
}

TEST_CASE("cli: --version", "[cli]") {
  TempDir dir;
  RUN_SPH(r, Args{"--version"}, "", dir.path());
  CHECK(r.status == 0);
  // A build with MPI domain decomposition says so.
  CHECK(r.out ==
        std::string("sph ") + sph::kVersion + (sph::builtWithMpi() ? " (MPI)" : "") + "\n");
  // The version is dotted numbers.
  const std::string version = sph::kVersion;
  CHECK(!version.empty());
  CHECK(version.find_first_not_of("0123456789.") == std::string::npos);
  CHECK(countOf(version, ".") >= 1);
}

TEST_CASE("cli: an unknown flag is an error naming it", "[cli]") {
  TempDir dir;
  RUN_SPH(r, (Args{"-bogus", "-in", "x"}), "print \"not run\"\n", dir.path());
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("ERROR: command line: unknown option '-bogus' (expected -in,", 0) == 0);
  CHECK(countOf(r.err, "\n") == 1);
  CHECK_FALSE(dir.exists("log.sph"));
}

TEST_CASE("cli: a flag without its value", "[cli]") {
  TempDir dir;
  RUN_SPH(r, (Args{"-in"}), "", dir.path());
  CHECK(r.status == 1);
  CHECK(r.err == "ERROR: command line: -in expects an input file name, got nothing\n");
}

TEST_CASE("cli: quit, exit and the end of input set the exit status", "[cli]") {
  TempDir dir;
  SECTION("quit 3") {
    RUN_SPH(r, Args{}, "print \"a\"\nquit 3\nprint \"b\"\n", dir.path());
    CHECK(r.status == 3);
    CHECK(r.out == "a\n");
    CHECK(r.err.empty());
  }
  SECTION("quit 3 in a -in file") {
    dir.write("in.quit", "print \"a\"\nquit 3\nprint \"b\"\n");
    RUN_SPH(r, (Args{"-in", "in.quit"}), "", dir.path());
    CHECK(r.status == 3);
    CHECK(r.out == "a\n");
  }
  SECTION("quit") {
    RUN_SPH(r, Args{}, "quit\nquit 5\n", dir.path());
    CHECK(r.status == 0);
  }
  SECTION("exit") {
    RUN_SPH(r, Args{}, "exit\nquit 5\nprint \"b\"\n", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out.empty());
  }
  SECTION("exit 7") {
    RUN_SPH(r, Args{}, "exit 7\n", dir.path());
    CHECK(r.status == 7);
  }
  SECTION("the end of input") {
    RUN_SPH(r, Args{}, "print \"last\"", dir.path());  // no newline at the end
    CHECK(r.status == 0);
    CHECK(r.out == "last\n");
  }
  SECTION("empty input") {
    RUN_SPH(r, Args{}, "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    CHECK(r.err.empty());
  }
  SECTION("quit 256 is out of range") {
    RUN_SPH(r, Args{}, "quit 256\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err == locatedError("quit: expected an exit status from 0 to 255, got '256'", "stdin:1",
                                "quit 256", "256"));
  }
}

TEST_CASE("cli: numbers are parsed strictly", "[cli]") {
  TempDir dir;
  SECTION("a good number is accepted") {
    RUN_SPH(r, Args{}, "pair_style sph wendland 1e-3\ninfo pairs\n", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out ==
          "pair style: sph, kernel wendland, h = 0.001 m (support 0.002 m)\n"
          "  pair loop: wendland 3D over cluster pairs, compiled for pressure only, one particle "
          "mass\n");
  }
  SECTION("every optional term is listed with its values") {
    RUN_SPH(r, Args{},
            "pair_style sph wendland 1e-3 artVisc 0.1 0 20 1e-8 tensCorr 0.2 laminarVisc 1e-6\n"
            "info pairs\n",
            dir.path());
    CHECK(r.status == 0);
    CHECK(r.out ==
          "pair style: sph, kernel wendland, h = 0.001 m (support 0.002 m)\n"
          "  artVisc: alpha = 0.1, beta = 0, c_ab = 20 m/s, eta^2 = 1e-08 m^2\n"
          "  tensCorr: epsilon = 0.2, delta_p = lattice spacing\n"
          "  laminarVisc: nu = 1e-06 m^2/s\n"
          "  pair loop: wendland 3D over cluster pairs, generic loop (not compiled) for artVisc + "
          "tensCorr + laminarVisc\n");
  }
  for (const std::string word : {"1e-3x", "nan", "inf", "1e400", "-inf", "0x10", "1,5"}) {
    DYNAMIC_SECTION("H = " << word) {
      const std::string line = "pair_style sph wendland " + word;
      RUN_SPH(r, Args{}, line + "\ninfo pairs\n", dir.path());
      CHECK(r.status == 1);
      CHECK(r.out.empty());
      CHECK(r.err.find("'" + word + "'") != std::string::npos);
      CHECK(r.err == locatedError(kBadH + "'" + word + "'", "stdin:1", line, word));
    }
  }
}

TEST_CASE("cli: an unknown command suggests the nearest one", "[cli]") {
  TempDir dir;
  SECTION("pair_styel") {
    const std::string line = "pair_styel sph wendland 0.001";
    RUN_SPH(r, Args{}, line + "\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err == locatedError("unknown command 'pair_styel' (did you mean 'pair_style'?)",
                                "stdin:1", line, "pair_styel"));
  }
  SECTION("a prefix") {
    RUN_SPH(r, Args{}, "vari a index 1\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err.find("ERROR: unknown command 'vari' (did you mean 'variable'?) (stdin:1)\n") == 0);
  }
  SECTION("nothing near") {
    RUN_SPH(r, Args{}, "zzzzzzzz 1\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err.find("ERROR: unknown command 'zzzzzzzz' (stdin:1)\n") == 0);
  }
}

TEST_CASE("cli: include", "[cli]") {
  TempDir dir;
  SECTION("an included file runs in place") {
    dir.write("part.sph", "print \"inside\"\n");
    dir.write("main.sph", "print \"first\"\ninclude part.sph\nprint \"last\"\n");
    RUN_SPH(r, (Args{"-in", "main.sph"}), "", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "first\ninside\nlast\n");
  }
  SECTION("an error inside an included file names that file") {
    dir.write("part.sph", "print \"inside\"\nbogus_command\n");
    dir.write("main.sph", "include part.sph\nprint \"last\"\n");
    RUN_SPH(r, (Args{"-in", "main.sph"}), "", dir.path());
    CHECK(r.status == 1);
    CHECK(r.out == "inside\n");
    CHECK(r.err.find("ERROR: unknown command 'bogus_command' (part.sph:2)\n") == 0);
  }
  SECTION("a missing file is named") {
    dir.write("main.sph", "print \"first\"\ninclude missing.sph\nprint \"last\"\n");
    RUN_SPH(r, (Args{"-in", "main.sph"}), "", dir.path());
    CHECK(r.status == 1);
    CHECK(r.out == "first\n");
    CHECK(r.err ==
          locatedError("include: cannot open input file 'missing.sph': No such file or directory",
                       "main.sph:2", "include missing.sph", "missing.sph"));
  }
  SECTION("a file that includes itself stops at the depth limit") {
    dir.write("self.sph", "print \"in\"\ninclude self.sph\nprint \"never\"\n");
    RUN_SPH(r, (Args{"-in", "self.sph"}), "", dir.path());
    CHECK(r.status == 1);
    const size_t depth = sph::Interpreter::kMaxIncludeDepth;
    CHECK(r.err == locatedError("include: more than " + std::to_string(depth) +
                                    " nested input files (does 'self.sph' include itself?)",
                                "self.sph:2", "include self.sph", "self.sph"));
    CHECK(countOf(r.out, "in\n") >= 2);
    CHECK(countOf(r.out, "in\n") <= depth + 1);
    CHECK(r.out.find("never") == std::string::npos);
  }
}

TEST_CASE("cli: shell, and -safe refusing it", "[cli]") {
  TempDir dir;
  SECTION("shell echo hi") {
    RUN_SPH(r, Args{}, "print \"before\"\nshell echo hi\nprint \"after\"\n", dir.path());
    CHECK(r.status == 0);
    CHECK(r.out == "before\nhi\nafter\n");
  }
  SECTION("shell runs in the working directory") {
    RUN_SPH(r, Args{}, "shell touch made_by_shell\n", dir.path());
    CHECK(r.status == 0);
    CHECK(dir.exists("made_by_shell"));
  }
  SECTION("-safe") {
    RUN_SPH(r, (Args{"-safe"}), "shell echo hi\nprint \"after\"\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err == locatedError("shell: refused: sph was started with -safe", "stdin:1",
                                "shell echo hi", "shell"));
  }
  SECTION("-safe refuses even shell cd") {
    RUN_SPH(r, (Args{"-safe"}), "shell cd /\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err.find("ERROR: shell: refused: sph was started with -safe (stdin:1)\n") == 0);
  }
}

TEST_CASE("cli: -safe keeps the script's files inside the working folder", "[cli]") {
  TempDir dir;
  const std::string why = "-safe allows only relative paths below the working folder, without '..'";
  // Each line fails on its own; the relative paths beside them work.
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"print hi file /tmp/sph_safe.txt", "print: cannot write '/tmp/sph_safe.txt': " + why},
      {"print hi file ../sph_safe.txt", "print: cannot write '../sph_safe.txt': " + why},
      {"log /tmp/sph_safe.log", "log: cannot write '/tmp/sph_safe.log': " + why},
      {"include /etc/hostname", "include: cannot read '/etc/hostname': " + why},
      {"include sub/../../x.sph", "include: cannot read 'sub/../../x.sph': " + why},
  };
  for (const auto& [line, message] : refused) {
    INFO(line);
    RUN_SPH(r, (Args{"-safe"}), line + "\n", dir.path());
    CHECK(r.status == 1);
    CHECK(r.err.rfind("ERROR: " + message + " (stdin:1)", 0) == 0);
  }
  CHECK_FALSE(std::filesystem::exists("/tmp/sph_safe.txt"));
  RUN_SPH(ok, (Args{"-safe"}), "print hi file out/inside.txt\n", dir.path());
  CHECK(ok.status == 0);
  CHECK(dir.read("out/inside.txt") == "hi\n");
  // Without -safe the same absolute path is fine.
  RUN_SPH(free, Args{}, "print hi file " + dir.file("abs.txt") + "\n", dir.path());
  CHECK(free.status == 0);
  CHECK(dir.exists("abs.txt"));
}
