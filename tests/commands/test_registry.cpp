// The one registry: every entry documented, every file in commands/ registered.
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "app/registry.h"

using namespace sph;

TEST_CASE("every registry entry has a summary, usage, help with an example", "[registry]") {
  const Registry& registry = commandRegistry();
  REQUIRE(registry.all().size() >= 17);
  for (const auto& e : registry.all()) {
    INFO(e.name);
    CHECK_FALSE(e.summary.empty());
    CHECK(e.summary.find('\n') == std::string::npos);
    CHECK(e.usage.rfind(e.kind == EntryKind::Command ? e.name : std::string(styleCommand(e.kind)),
                        0) == 0);
    CHECK(e.help.find("Example") != std::string::npos);
    CHECK(e.run != nullptr);
  }
}

TEST_CASE("registering an entry without help is refused", "[registry]") {
  Registry r;
  Entry e{EntryKind::Command, "x", "summary", "x", "", [](Session&, const Args&) {}};
  CHECK_THROWS_WITH(r.add(e), "registry: command 'x' lacks a summary, usage, help or handler");
  e.help = "help. Example: x";
  CHECK_THROWS_WITH(r.add(e), "registry: command 'x' lacks a restart role");
  e.restart = RestartRole::Stateless;
  r.add(e);
  CHECK_THROWS_WITH(r.add(e), "registry: duplicate command 'x'");
  Entry style{EntryKind::FixStyle, "y",          "summary",
              "fix ID G y",        "Example: y", [](Session&, const Args&) {}};
  style.restart = RestartRole::Replayed;
  CHECK_THROWS_WITH(r.add(style), "registry: fix style 'y' has a restart role");
}

TEST_CASE("the registry and the files in commands/ match one to one", "[registry]") {
  // A command NAME lives in commands/NAME.cpp; a style lives in <command>_<style>.cpp with
  // '/' as '_' (pair_sph.cpp, fix_nve_sph.cpp). exit shares quit.cpp.
  std::set<std::string> files;
  for (const auto& f : std::filesystem::directory_iterator(SPH_SOURCE_DIR "/commands")) {
    if (f.path().extension() == ".cpp" && f.path().stem() != "command_list") {
      files.insert(f.path().stem().string());
    }
  }
  std::set<std::string> expected;
  for (const auto& e : commandRegistry().all()) {
    const std::string prefix =
        e.kind == EntryKind::PairStyle ? "pair" : std::string(styleCommand(e.kind));
    std::string file = e.kind == EntryKind::Command ? e.name : prefix + "_" + e.name;
    for (char& c : file) {
      if (c == '/') c = '_';
    }
    if (file == "exit") file = "quit";
    expected.insert(file);
  }
  CHECK(files == expected);
}
