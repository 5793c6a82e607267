// The committed command reference (share/doc/commands.md) is what `sph -h markdown` prints.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "app/command_reference.h"
#include "app/registry.h"
#include "run_binary.h"

using namespace sphtest;

namespace {
std::string committedReference() {
  std::ifstream in(SPH_SOURCE_DIR "/share/doc/commands.md", std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

TEST_CASE("reference: share/doc/commands.md is what sph -h markdown prints", "[cli][reference]") {
  TempDir dir;
  const RunResult r = runSph({"-h", "markdown"}, "", dir.path());
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  CHECK_FALSE(dir.exists("log.sph"));
  CHECK(r.out == sph::commandReferenceMarkdown(sph::commandRegistry()));
  // When this fails, the help text changed: build/sph -h markdown > share/doc/commands.md
  const bool fresh = r.out == committedReference();
  INFO("share/doc/commands.md is stale: run build/sph -h markdown > share/doc/commands.md");
  CHECK(fresh);
}

TEST_CASE("reference: every entry has a heading, its usage and help, and a contents link",
          "[reference]") {
  const auto& registry = sph::commandRegistry();
  const std::string md = sph::commandReferenceMarkdown(registry);
  for (const auto& e : registry.all()) {
    const std::string heading = e.kind == sph::EntryKind::Command
                                    ? e.name
                                    : std::string(sph::styleCommand(e.kind)) + " " + e.name;
    INFO(heading);
    // A help text must not close the code fence it is printed in.
    CHECK(e.help.find("```") == std::string::npos);
    CHECK(md.find("\n### " + heading + "\n\n" + e.summary + "\n\n```\n" + e.usage +
                  "\n```\n\n```\n" + e.help + "\n```\n") != std::string::npos);
    CHECK(md.find("[" + e.name + "](#" + sph::markdownAnchor(heading) + ")") != std::string::npos);
    // A style is listed, with its summary, in the section of the command that names it.
    if (e.kind != sph::EntryKind::Command) {
      const std::string command = "\n### " + std::string(sph::styleCommand(e.kind)) + "\n";
      const size_t section = md.find(command);
      REQUIRE(section != std::string::npos);
      const size_t item =
          md.find("- [" + e.name + "](#" + sph::markdownAnchor(heading) + "): " + e.summary + "\n");
      CHECK(item > section);
      CHECK(item < md.find("\n### ", section + command.size()));
    }
  }
  CHECK(sph::markdownAnchor("fix nve/sph") == "fix-nvesph");
  CHECK(sph::markdownAnchor("pair_style sph/taitwater/morris") == "pair_style-sphtaitwatermorris");
  CHECK(sph::markdownAnchor("Pair styles") == "pair-styles");
}

TEST_CASE("reference: every entry has an example and says how LAMMPS or LIGGGHTS differ",
          "[reference]") {
  for (const auto& e : sph::commandRegistry().all()) {
    INFO(e.name);
    CHECK(e.help.find("Example") != std::string::npos);
    // "As LAMMPS's ...", "sph's own: LAMMPS has no ...", or what they spell differently.
    CHECK((e.help.find("LAMMPS") != std::string::npos ||
           e.help.find("LIGGGHTS") != std::string::npos));
  }
}
