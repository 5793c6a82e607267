#pragma once
#include <string>

namespace sph {

class Registry;

// The command reference as Markdown (share/doc/commands.md): every command and style with its
// summary, syntax and whole help text, grouped by kind, with a table of contents. Written from
// the registry, so `help`, `sph -h` and the document cannot disagree.
std::string commandReferenceMarkdown(const Registry& registry);

// The anchor GitHub gives a Markdown heading: lower case, spaces to '-', other punctuation
// than '-' and '_' dropped ("fix nve/sph" -> "fix-nvesph").
std::string markdownAnchor(const std::string& heading);

}  // namespace sph
