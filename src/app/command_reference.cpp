#include "app/command_reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "app/registry.h"

namespace sph {

namespace {
constexpr EntryKind kKinds[] = {EntryKind::Command,   EntryKind::PairStyle,
                                EntryKind::FixStyle,  EntryKind::RegionStyle,
                                EntryKind::DumpStyle, EntryKind::ComputeStyle};

std::string sectionTitle(EntryKind kind) {
  std::string title(entryKindName(kind));
  title[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(title[0])));
  return title + "s";
}

// "fix nve/sph", "pair_style sph", "run": how a user names the entry.
std::string heading(const Entry& e) {
  if (e.kind == EntryKind::Command) return e.name;
  return fmt::format("{} {}", styleCommand(e.kind), e.name);
}

std::vector<const Entry*> sorted(const Registry& registry, EntryKind kind) {
  auto entries = registry.entries(kind);
  std::sort(entries.begin(), entries.end(),
            [](const Entry* a, const Entry* b) { return a->name < b->name; });
  return entries;
}
}  // namespace

std::string markdownAnchor(const std::string& text) {
  std::string anchor;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '_' || c == '-') {
      anchor += static_cast<char>(std::tolower(u));
    } else if (c == ' ') {
      anchor += '-';
    }
  }
  return anchor;
}

std::string commandReferenceMarkdown(const Registry& registry) {
  std::string out =
      "# sph command reference\n\n"
      "Every command and style of sph, with its syntax, its arguments and keywords, an example "
      "and where LAMMPS or LIGGGHTS spell it differently. This file is generated from sph's own "
      "help: `help NAME` in sph prints the same text, and `build/sph -h markdown > "
      "share/doc/commands.md` writes it anew (a test fails when it is stale).\n\n"
      "Units are those of `units si` unless a text says otherwise. Three things differ from "
      "LAMMPS's SPH package throughout: sph's `H` is the smoothing length (the kernel reaches "
      "2H; LAMMPS's SPH \"h\" is the support), the fourth `artVisc` value is eta^2 itself, added "
      "to r^2, and `region` coordinates are lattice units unless `units box` is given.\n";
  out += "\n## Contents\n";
  for (EntryKind kind : kKinds) {
    const auto entries = sorted(registry, kind);
    if (entries.empty()) continue;
    out += fmt::format("\n**[{}](#{})**:", sectionTitle(kind), markdownAnchor(sectionTitle(kind)));
    const char* separator = " ";
    for (const auto* e : entries) {
      out += fmt::format("{}[{}](#{})", separator, e->name, markdownAnchor(heading(*e)));
      separator = ", ";
    }
    out += "\n";
  }
  for (EntryKind kind : kKinds) {
    const auto entries = sorted(registry, kind);
    if (entries.empty()) continue;
    out += fmt::format("\n## {}\n", sectionTitle(kind));
    for (const auto* e : entries) {
      out += fmt::format("\n### {}\n\n{}\n\n```\n{}\n```\n\n```\n{}\n```\n", heading(*e),
                         e->summary, e->usage, e->help);
      // A command that names styles lists them, as `help` does.
      for (EntryKind styles : kKinds) {
        if (e->kind != EntryKind::Command || styleCommand(styles) != e->name) continue;
        out += fmt::format("\n{}:\n\n", sectionTitle(styles));
        for (const auto* style : sorted(registry, styles)) {
          out += fmt::format("- [{}](#{}): {}\n", style->name, markdownAnchor(heading(*style)),
                             style->summary);
        }
      }
    }
  }
  return out;
}

}  // namespace sph
