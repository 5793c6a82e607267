// The deterministic slice of the fuzzing harness (scripts/fuzz runs the open-ended one): every
// seed script, then mutations of them from a fixed seed, each in a fresh session with the
// harness's limits. Under scripts/test-sanitized the same inputs run with AddressSanitizer
// and UndefinedBehaviorSanitizer. An input may fail with an ERROR; an internal error, an
// exception that escapes or a sanitizer report fails the test.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "app/registry.h"
#include "fuzz/fuzz_one_input.h"

namespace {
std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Words a mutation may put in: every command and style, keywords, awkward numbers and
// punctuation of the input language.
std::vector<std::string> dictionary() {
  std::vector<std::string> words;
  for (const sph::Entry& e : sph::commandRegistry().all()) words.push_back(e.name);
  for (const char* w : {"0",
                        "-1",
                        "1",
                        "2",
                        "3",
                        "1e308",
                        "-1e308",
                        "1e-308",
                        "nan",
                        "inf",
                        "-inf",
                        "1e9",
                        "4294967297",
                        "9223372036854775807",
                        "-9223372036854775808",
                        "0.5",
                        "NULL",
                        "*",
                        "**",
                        "1*",
                        "*2",
                        "INF",
                        "EDGE",
                        "all",
                        "none",
                        "yes",
                        "no",
                        "every",
                        "upto",
                        "units",
                        "box",
                        "lattice",
                        "side",
                        "out",
                        "in",
                        "delete",
                        "v_x",
                        "c_rmax",
                        "$x",
                        "${n}",
                        "$(1/0)",
                        "$(v_e)",
                        "\"",
                        "'",
                        "\"\"\"",
                        "&",
                        "#",
                        "{",
                        "}",
                        "(",
                        ")",
                        "x",
                        "y",
                        "z",
                        "vx",
                        "rho",
                        "e",
                        "p",
                        "mass",
                        "type",
                        "id",
                        "SELF",
                        "top",
                        "a.restart",
                        "s_*.restart",
                        "out/v_*.vtu",
                        "scene.data",
                        "in.sph",
                        "../x",
                        "/tmp/x",
                        "\t",
                        ""}) {
    words.push_back(w);
  }
  return words;
}

// One random change to a script: lines deleted, repeated, swapped or spliced in from another
// seed, a word replaced, bytes inserted, or the text cut short.
std::string mutate(const std::string& text, const std::vector<std::string>& seeds,
                   const std::vector<std::string>& words, std::mt19937_64& random) {
  std::vector<std::string> lines = linesOf(text);
  if (lines.empty()) lines.push_back("");
  const auto pick = [&](size_t n) {
    return static_cast<size_t>(random() % std::max<size_t>(n, 1));
  };
  switch (random() % 8) {
    case 0:
      lines.erase(lines.begin() + static_cast<long>(pick(lines.size())));
      break;
    case 1: {
      const std::string line = lines[pick(lines.size())];
      lines.insert(lines.begin() + static_cast<long>(pick(lines.size() + 1)), line);
      break;
    }
    case 2:
      std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
      break;
    case 3: {
      const std::vector<std::string> other = linesOf(seeds[pick(seeds.size())]);
      if (!other.empty()) {
        lines.insert(lines.begin() + static_cast<long>(pick(lines.size() + 1)),
                     other[pick(other.size())]);
      }
      break;
    }
    case 4:
    case 5: {  // a word replaced
      std::string& line = lines[pick(lines.size())];
      std::vector<std::pair<size_t, size_t>> spans;
      for (size_t at = 0; at < line.size();) {
        const size_t start = line.find_first_not_of(" \t", at);
        if (start == std::string::npos) break;
        const size_t end = std::min(line.find_first_of(" \t", start), line.size());
        spans.emplace_back(start, end - start);
        at = end;
      }
      if (spans.empty()) {
        line = words[pick(words.size())];
      } else {
        const auto [start, length] = spans[pick(spans.size())];
        line.replace(start, length, words[pick(words.size())]);
      }
      break;
    }
    case 6: {  // bytes inserted
      std::string joined = joinLines(lines);
      const size_t at = pick(joined.size() + 1);
      std::string bytes;
      for (size_t k = 0, n = 1 + pick(4); k < n; ++k) bytes += static_cast<char>(random() & 0xff);
      return joined.insert(at, bytes);
    }
    default: {  // cut short
      const std::string joined = joinLines(lines);
      return joined.substr(0, pick(joined.size() + 1));
    }
  }
  return joinLines(lines);
}

bool isInternalError(const std::string& error) {
  return error.find("internal error") != std::string::npos;
}
}  // namespace

TEST_CASE("fuzz slice: every seed script runs in the harness without an internal error", "[fuzz]") {
  const auto files = sph::fuzz::seedFiles(SPH_SOURCE_DIR);
  REQUIRE(files.size() >= 20);
  for (const std::string& file : files) {
    INFO(file);
    std::string error;
    REQUIRE_NOTHROW(error = sph::fuzz::runOneInput(sph::fuzz::seedInput(SPH_SOURCE_DIR, file)));
    INFO(error);
    CHECK_FALSE(isInternalError(error));
    // The harness's own seeds are small enough to run to their end within its limits.
    if (file.find("tests/fuzz/seeds/") != std::string::npos) CHECK(error.empty());
  }
}

TEST_CASE("fuzz slice: 1000 mutations of the seeds from a fixed seed", "[fuzz]") {
  std::vector<std::string> seeds;
  for (const std::string& file : sph::fuzz::seedFiles(SPH_SOURCE_DIR)) {
    seeds.push_back(sph::fuzz::seedInput(SPH_SOURCE_DIR, file));
  }
  const std::vector<std::string> words = dictionary();
  std::mt19937_64 random(20261217);
  size_t failed = 0, ran = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string input = seeds[random() % seeds.size()];
    for (int m = 0, n = 1 + static_cast<int>(random() % 4); m < n; ++m) {
      input = mutate(input, seeds, words, random);
    }
    INFO("input " << k << ":\n" << input);
    std::string error;
    REQUIRE_NOTHROW(error = sph::fuzz::runOneInput(input));
    INFO(error);
    CHECK_FALSE(isInternalError(error));
    (error.empty() ? ran : failed) += 1;
    // SPH_FUZZ_SLICE_LOG=1: each input's first error line on stderr, to see what it reaches.
    if (std::getenv("SPH_FUZZ_SLICE_LOG")) {
      std::fprintf(stderr, "%d: %s\n", k, error.substr(0, error.find('\n')).c_str());
    }
  }
  // Both kinds occur: the mutations reach past the first error and also break scripts.
  CHECK(ran > 20);
  CHECK(failed > 100);
}
