// The input-line rules: comments, continuation, quotes and word positions.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "shell/words.h"

using namespace sph;

namespace {
std::vector<std::string> texts(const std::string& line) {
  std::vector<std::string> out;
  for (const auto& w : splitWords(line)) out.push_back(w.text);
  return out;
}
}  // namespace

TEST_CASE("words are split on white space and quotes group them", "[words]") {
  CHECK(texts("a  b\tc") == std::vector<std::string>{"a", "b", "c"});
  CHECK(texts("print \"a b\" 'c d' e") == std::vector<std::string>{"print", "a b", "c d", "e"});
  CHECK(texts("x \"it's\" 'say \"hi\"'") == std::vector<std::string>{"x", "it's", "say \"hi\""});
  CHECK(texts("a\"b c\"d") == std::vector<std::string>{"ab cd"});
  CHECK(texts("print \"\"\"one\ntwo \"quoted\" \"\"\"") ==
        std::vector<std::string>{"print", "one\ntwo \"quoted\" "});
  CHECK(texts("   ").empty());
}

TEST_CASE("words remember their column and width for the caret", "[words]") {
  const auto words = splitWords("pair_style  sph \"a b\"");
  REQUIRE(words.size() == 3);
  CHECK(words[1].column == 12);
  CHECK(words[1].width == 3);
  CHECK(words[2].column == 16);
  CHECK(words[2].width == 5);
}

TEST_CASE("an unterminated quote is an error naming the quote", "[words]") {
  CHECK_THROWS_WITH(splitWords("print \"abc"), "unterminated quote \" in line");
  CHECK_THROWS_WITH(splitWords("print 'abc"), "unterminated quote ' in line");
  CHECK_THROWS_WITH(splitWords("print \"\"\"abc"), "unterminated triple quote \"\"\" in line");
  try {
    splitWords("a b \"c");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.word() == 2);
  }
}

TEST_CASE("comments start at # outside quotes", "[words]") {
  CHECK(stripComment("run 10 # ten steps") == "run 10 ");
  CHECK(stripComment("print \"#1\" # real") == "print \"#1\" ");
  CHECK(stripComment("print '#' \"\"\"#\"\"\"") == "print '#' \"\"\"#\"\"\"");
  CHECK(stripComment("# whole line").empty());
}

TEST_CASE("a trailing & continues the line and \"\"\" stays open across lines", "[words]") {
  CHECK(continuesOnNextLine("pair_style sph &"));
  CHECK(continuesOnNextLine("pair_style sph &   "));
  CHECK_FALSE(continuesOnNextLine("a & b"));
  CHECK_FALSE(continuesOnNextLine(""));
  CHECK(hasOpenTripleQuote("print \"\"\"abc"));
  CHECK_FALSE(hasOpenTripleQuote("print \"\"\"abc\"\"\""));
  CHECK_FALSE(hasOpenTripleQuote("print '\"\"\"'"));
}
