// Exact error texts for a table of bad lines: the message, the location and the caret.
#include <catch2/catch.hpp>

#include "shell/text_check.h"
#include "test_session.h"

using sph::test::TestSession;

TEST_CASE("bad lines give one exact ERROR line each", "[errors]") {
  const std::vector<std::pair<std::string, std::string>> table = {
      {"pair_styel sph", "ERROR: unknown command 'pair_styel' (did you mean 'pair_style'?)"},
      {"frobnicate", "ERROR: unknown command 'frobnicate'"},
      {"pair_style sphh wendland 0.001",
       "ERROR: pair_style: unknown pair style 'sphh' (did you mean 'sph'?)"},
      {"pair_style sph wendland 1e-3x",
       "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), got "
       "'1e-3x'"},
      {"pair_style sph wendland nan",
       "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), got "
       "'nan'"},
      {"pair_style sph wendland 1e400",
       "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), got "
       "'1e400'"},
      {"pair_style sph quintic5 0.001",
       "ERROR: pair_style sph: expected a kernel (cubicspline, wendland, wendlandc4, quintic or "
       "lucy), got 'quintic5'"},
      {"pair_style sph wendland",
       "ERROR: pair_style sph: expected KERNEL H [artVisc ...] [tensCorr ...] [laminarVisc ...] "
       "[heatConduction D] [gradientCorrection], got 1 argument"},
      {"pair_style sph wendland 0.001 artVisc 1e-4 0 1484.",
       "ERROR: pair_style sph: expected ETA2 after artVisc, eta^2 in m^2 added to r^2 (> 0, "
       "typically 0.01 H^2), got nothing"},
      {"pair_style sph wendland 0.001 artVisc -1 0 1484. 1e-8",
       "ERROR: pair_style sph: expected ALPHA after artVisc (a number >= 0), got '-1'"},
      {"pair_style sph wendland 0.001 artVisc 1 0 inf 1e-8",
       "ERROR: pair_style sph: expected CAB after artVisc, the sound speed in m/s (> 0), got "
       "'inf'"},
      {"pair_style sph wendland 0.001 tensCorr 0",
       "ERROR: pair_style sph: expected EPSILON after tensCorr (a positive number, e.g. 0.2), got "
       "'0'"},
      {"pair_style sph wendland 0.001 tensCorr 0.2 -1e-3",
       "ERROR: pair_style sph: expected DELTAP after tensCorr EPSILON, a spacing in m (> 0), got "
       "'-1e-3'"},
      {"pair_style sph wendland 0.001 laminarVisc",
       "ERROR: pair_style sph: expected NU after laminarVisc, in m^2/s (> 0), got nothing"},
      {"pair_style sph lucy 0.01 heatConduction 0",
       "ERROR: pair_style sph: expected D after heatConduction, in m^2/s (> 0), got '0'"},
      {"pair_style sph wendland 0.001 tensCorr 0.2 tensCorr 0.3",
       "ERROR: pair_style sph: tensCorr given twice"},
      {"pair_style sph wendland 0.001 artvisc 1 0 1 1",
       "ERROR: pair_style sph: expected artVisc, tensCorr, laminarVisc, heatConduction or "
       "gradientCorrection, got 'artvisc'"},
      {"pair_style sph wendland 0.001 gradientCorrection yes",
       "ERROR: pair_style sph: expected a keyword after gradientCorrection, which takes no value, "
       "got 'yes'"},
      {"pair_style sph wendland 0.001 gradientCorrection 1 artVisc 0.1 0 20 1e-8",
       "ERROR: pair_style sph: expected a keyword after gradientCorrection, which takes no value, "
       "got '1'"},
      {"pair_style sph wendland 0.001 gradientCorrection laminarVisc 1e-6 gradientCorrection",
       "ERROR: pair_style sph: gradientCorrection given twice"},
      {"variable a-b equal 2",
       "ERROR: variable: expected a variable name of letters, digits and _, got 'a-b'"},
      {"variable a equals 2",
       "ERROR: variable: expected a variable style (index, loop, equal, string, atom, delete, "
       "universe or uloop), got 'equals'"},
      {"variable a universe",
       "ERROR: variable: expected at least one value after universe, got 0 "
       "arguments"},
      {"variable a uloop 3 4", "ERROR: variable: expected pad or nothing after uloop N, got '4'"},
      {"variable a uloop 1 2 pad",
       "ERROR: variable: expected N [pad] after uloop, got 3 arguments (unexpected 'pad')"},
      {"variable a loop 0",
       "ERROR: variable: expected N, a positive number of loop values, got '0'"},
      {"variable a loop 5 2", "ERROR: variable: expected N2 >= N1 = 5, got '2'"},
      {"variable a equal 2*/3",
       "ERROR: variable: bad expression '2*/3': expected a number, a name or '(' but found '/' "
       "(at character 3)"},
      {"print $(1/0)", "ERROR: in expression '1/0': division by zero"},
      {"print ${undefined}", "ERROR: substitution: undefined variable 'undefined'"},
      {"print \"unterminated", "ERROR: unterminated quote \" in line"},
      {"next nothing", "ERROR: next: expected an existing index or loop variable, got 'nothing'"},
      {"quit 300", "ERROR: quit: expected an exit status from 0 to 255, got '300'"},
      {"quit 1 2", "ERROR: quit: expected [STATUS], got 2 arguments (unexpected '2')"},
      {"echo loud", "ERROR: echo: expected none, screen, log or both, got 'loud'"},
      {"if \"1\" \"print x\" \"print y\"", "ERROR: if: expected then, got 'print x'"},
      {"if \"1\" then",
       "ERROR: if: expected \"COND\" then \"CMD\" ... [elif \"COND\" \"CMD\" ...] "
       "[else \"CMD\" ...], got 2 arguments"},
      {"if \"1\" then \"print a\" else", "ERROR: if: expected a command after else, got nothing"},
      {"info everything",
       "ERROR: info: expected system, particles, fixes, pairs, variables or memory, got 'everything'"},
      {"include /nonexistent/file.sph",
       "ERROR: include: cannot open input file '/nonexistent/file.sph': No such file or directory"},
      {"label", "ERROR: label: expected one label name, got 0 arguments"},
      {"print x file", "ERROR: print: expected a file name, got nothing"},
      {"log", "ERROR: log: expected FILE|none [append], got 0 arguments"},
  };
  for (const auto& [line, expected] : table) {
    TestSession t;
    INFO(line);
    CHECK(t.errorOf(line) == expected + " (in.test:1)");
  }
}

TEST_CASE("the error shows the line with a caret under the offending word", "[errors]") {
  TestSession t;
  const auto error =
      t.run("print ok\n\npair_style sph wendland -0.001 artVisc 1e-4 0 1484. 1e-8\n");
  REQUIRE(error);
  CHECK(*error ==
        "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), got "
        "'-0.001' (in.test:3)\n"
        "  pair_style sph wendland -0.001 artVisc 1e-4 0 1484. 1e-8\n"
        "                          ^^^^^^");
}

TEST_CASE("a missing word puts the caret after the line", "[errors]") {
  TestSession t;
  const auto error = t.run("pair_style sph wendland 0.001 laminarVisc\n");
  REQUIRE(error);
  CHECK(error->substr(error->find('\n') + 1) ==
        "  pair_style sph wendland 0.001 laminarVisc\n"
        "                                            ^");
}

TEST_CASE("a bad substitution puts the caret under the $", "[errors]") {
  TestSession t;
  const auto error = t.run("print \"a\" ${nope} # comment\n");
  REQUIRE(error);
  CHECK(*error ==
        "ERROR: substitution: undefined variable 'nope' (in.test:1)\n"
        "  print \"a\" ${nope} \n"
        "            ^");
}

TEST_CASE("an error leaves the state as it was", "[errors]") {
  TestSession t;
  REQUIRE_FALSE(t.run("pair_style sph wendland 0.001 artVisc 1e-4 0 1484. 1e-8\n"));
  REQUIRE(t.run("pair_style sph cubicspline 0.002 tensCorr 0.2 laminarVisc -1\n"));
  const auto& pair = t.session().system().pair;
  REQUIRE(pair);
  CHECK(pair->kernel == sph::KernelKind::Wendland);
  CHECK(pair->h == 0.001);
  CHECK_FALSE(pair->tensCorr);
  REQUIRE(t.run("variable x loop 0\n"));
  CHECK(t.session().variables().find("x") == nullptr);
}

TEST_CASE("an error in a command run by if names the if's line", "[errors]") {
  TestSession t;
  const auto error = t.run("print a\nif \"1\" then \"pair_style sph wendland -1\"\n");
  REQUIRE(error);
  CHECK(*error ==
        "ERROR: pair_style sph: expected H, the smoothing length in m (a positive number), got "
        "'-1' (in.test:2)\n"
        "  pair_style sph wendland -1\n"
        "                          ^^");
}

TEST_CASE("a line that is not text, or longer than 64 KiB, is refused without being shown",
          "[errors]") {
  TestSession t;
  CHECK(t.errorOf(std::string("print a\x00 b", 9)) ==
        "ERROR: input: expected text (UTF-8), got the byte 0x00 at column 8 (in.test:1)");
  CHECK(t.errorOf("print caf\xc3") ==
        "ERROR: input: expected text (UTF-8), got the byte 0xc3 at column 10 (in.test:1)");
  CHECK(t.errorOf("print \xc0\xaf") ==  // an overlong '/'
        "ERROR: input: expected text (UTF-8), got the byte 0xc0 at column 7 (in.test:1)");
  CHECK(t.errorOf("print \xed\xa0\x80") ==  // a surrogate
        "ERROR: input: expected text (UTF-8), got the byte 0xed at column 7 (in.test:1)");
  // Well-formed UTF-8, tabs and triple-quoted newlines are text.
  CHECK(t.errorOf("print \"caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\x8c\x8a\"\t# comment") == "");
  const std::string longest = "print " + std::string(sph::kMaxLineLength - 6, 'a');
  CHECK(t.errorOf(longest) == "");
  CHECK(t.errorOf(longest + "a") ==
        "ERROR: input: expected a line of at most 65536 characters, got 65537 characters "
        "(in.test:1)");
}
