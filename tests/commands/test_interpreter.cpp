// The interpreter: continuation, quotes, loops, branches, include, jump, quit.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_session.h"

using sph::test::TestSession;
namespace fs = std::filesystem;

namespace {
// A scratch directory, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    char pattern[] = "/tmp/sph-test-XXXXXX";
    path = mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};
}  // namespace

TEST_CASE("& joins lines and triple quotes span them", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(t.run("print &\n  \"joined\"\nprint \"\"\"two\nlines\"\"\"\n"));
  CHECK(t.output() == "joined\ntwo\nlines\n");
}

TEST_CASE("a loop with label, next and jump SELF runs once per value", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable a index 1 2 3\nlabel top\nprint \"a=$a\"\nnext a\njump SELF top\n"
            "print done\n"));
  CHECK(t.output() == "a=1\na=2\na=3\ndone\n");
}

TEST_CASE("nested loops over two variables", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable i loop 2\nlabel outer\nvariable j loop 2\nlabel inner\n"
            "print \"$i$j\"\nnext j\njump SELF inner\nnext i\njump SELF outer\n"));
  CHECK(t.output() == "11\n12\n21\n22\n");
}

TEST_CASE("if runs then, elif or else", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable x equal 2\n"
            "if \"${x} > 1\" then \"print big\" \"print twice\" else \"print small\"\n"
            "if \"$x < 1\" then \"print small\" elif \"$x == 2\" \"print two\" "
            "else \"print other\"\n"
            "if \"$x < 1\" then \"print small\" else \"print 'not small'\"\n"
            "if \"$x < 1\" then \"print small\"\n"));
  CHECK(t.output() == "big\ntwice\ntwo\nnot small\n");
}

TEST_CASE("if compares two plain words as strings, as LAMMPS does", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable mode index fast\n"
            "if \"${mode} == fast\" then \"print yes\" else \"print no\"\n"
            "if \"${mode} != fast\" then \"print yes\" else \"print no\"\n"
            "if \"${mode} == slow\" then \"print yes\" else \"print no\"\n"
            "if \"step == 0\" then \"print numeric\"\n"
            "if \" a.b/c:d-1==a.b/c:d-1 \" then \"print spaced\"\n"));
  CHECK(t.output() == "yes\nno\nno\nnumeric\nspaced\n");
  // A word against a number is an expression, and the word an unknown name.
  const auto error = t.errorOf("if \"fast == 1\" then \"print yes\"");
  CHECK(error.find("unknown name 'fast'") != std::string::npos);
}

TEST_CASE("print file and append create missing folders", "[interpreter]") {
  TempDir dir;
  TestSession t;
  const std::string file = (dir.path / "a/b/out.txt").string();
  REQUIRE_FALSE(
      t.run("print one file " + file + " screen no\nprint two append " + file + " screen no\n"));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "one\ntwo\n");
}

TEST_CASE("if can end a loop with jump", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(
      t.run("variable i loop 10\nlabel l\nif \"$i > 3\" then \"jump SELF end\"\n"
            "print $i\nnext i\njump SELF l\nlabel end\nprint end\n"));
  CHECK(t.output() == "1\n2\n3\nend\n");
}

TEST_CASE("include reads another file; errors name that file and line", "[interpreter]") {
  TempDir dir;
  const std::string inner = dir.write("inner.sph", "print inner\n\nbogus_command\n");
  TestSession t;
  const auto error = t.run("print outer\ninclude " + inner + "\nprint after\n");
  REQUIRE(error);
  CHECK(t.output() == "outer\ninner\n");
  CHECK(error->substr(0, error->find('\n')) ==
        "ERROR: unknown command 'bogus_command' (" + inner + ":3)");
}

TEST_CASE("an include that includes itself stops at the depth limit", "[interpreter]") {
  TempDir dir;
  const std::string self = (dir.path / "self.sph").string();
  dir.write("self.sph", "include " + self + "\n");
  TestSession t;
  const auto error = t.run("include " + self + "\n");
  REQUIRE(error);
  CHECK(error->substr(0, error->find('\n')) ==
        "ERROR: include: more than 32 nested input files (does '" + self + "' include itself?) (" +
            self + ":1)");
  CHECK(t.session().interpreter().depth() == 0);
}

TEST_CASE("jump to another file and to a missing label", "[interpreter]") {
  TempDir dir;
  const std::string other = dir.write("other.sph", "print skipped\nlabel here\nprint there\n");
  TestSession t;
  REQUIRE_FALSE(t.run("jump " + other + " here\nprint never\n"));
  CHECK(t.output() == "there\n");
  const auto error = t.run("jump SELF nowhere\n", "in.x");
  REQUIRE(error);
  CHECK(*error == "ERROR: jump: label 'nowhere' not found in 'in.x'");
}

TEST_CASE("quit stops at once with its status", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(t.run("print a\nquit 3\nprint b\n"));
  CHECK(t.quitStatus == 3);
  CHECK(t.output() == "a\n");
}

TEST_CASE("print writes and appends to files", "[interpreter]") {
  TempDir dir;
  const std::string file = (dir.path / "p.txt").string();
  TestSession t;
  REQUIRE_FALSE(t.run("print one file " + file + "\nprint two append " + file + " screen no\n"));
  CHECK(t.output() == "one\n");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK(text == "one\ntwo\n");
}

TEST_CASE("log writes commands and output to the log file", "[interpreter]") {
  TempDir dir;
  const std::string file = (dir.path / "log.test").string();
  TestSession t;
  REQUIRE_FALSE(t.run("log " + file + "\nprint logged\nlog none\nprint unlogged\n"));
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK(text == "print logged\nlogged\nlog none\n");
}

TEST_CASE("clear resets the scene but keeps variables", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(t.run("variable keep equal 1\npair_style sph wendland 0.001\nclear\n"));
  CHECK_FALSE(t.session().system().pair.has_value());
  CHECK(t.session().variables().find("keep") != nullptr);
}

TEST_CASE("help explains commands and styles", "[interpreter]") {
  TestSession t;
  REQUIRE_FALSE(t.run("help pair_style\n"));
  const std::string text = t.output();
  CHECK(text.find("usage: pair_style STYLE ARGS...") != std::string::npos);
  CHECK(text.find("sph                    weakly compressible SPH") != std::string::npos);
  // Its styles, each with its summary: sph's own and LAMMPS's.
  CHECK(text.find("sph/idealgas           LAMMPS's SPH ideal gas") != std::string::npos);
  CHECK(text.find("hybrid/overlay         LAMMPS's SPH pair styles together") != std::string::npos);
  REQUIRE_FALSE(t.run("help sph\n"));
  const std::string sph = t.output();
  for (const char* keyword : {"artVisc", "tensCorr", "laminarVisc", "ETA2", "DELTAP", "NU",
                              "cubicspline", "wendland", "Example"}) {
    INFO(keyword);
    CHECK(sph.find(keyword) != std::string::npos);
  }
  CHECK(t.errorOf("help pair_styl") ==
        "ERROR: help: no command or style named 'pair_styl' (did you mean 'pair_style'?) "
        "(in.test:1)");
}
