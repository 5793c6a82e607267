// help [COMMAND|STYLE] / help COMMAND STYLE
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/nearest_name.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
std::string describe(const Registry& registry, const Entry& e) {
  std::string out = fmt::format("{} ({}): {}\n\nusage: {}\n\n{}\n", e.name, entryKindName(e.kind),
                                e.summary, e.usage, e.help);
  // A command that names styles lists them; when there are only a few (pair_style), their
  // whole help follows, so `help pair_style` explains every keyword.
  for (EntryKind kind : {EntryKind::PairStyle, EntryKind::FixStyle, EntryKind::RegionStyle,
                         EntryKind::DumpStyle, EntryKind::ComputeStyle}) {
    if (e.kind != EntryKind::Command || styleCommand(kind) != e.name) continue;
    const auto styles = registry.entries(kind);
    out += fmt::format("\n{}s (help {} STYLE):\n", entryKindName(kind), e.name);
    for (const auto* style : styles) {
      out += fmt::format("  {:<22} {}\n", style->name, style->summary);
    }
    if (styles.size() <= 2) {
      for (const auto* style : styles) out += "\n" + describe(registry, *style);
    }
  }
  return out;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 0, 2, "[COMMAND|STYLE] or COMMAND STYLE");
  const Registry& registry = session.registry();
  if (args.size() == 1) {
    session.log().message("sph commands and styles; `help NAME` explains one of them." +
                          registryListing(registry));
    return;
  }
  std::vector<const Entry*> found;
  if (args.size() == 3) {
    // help pair_style sph / help fix nve/sph
    for (const auto& e : registry.all()) {
      if (e.kind != EntryKind::Command && styleCommand(e.kind) == args[1] && e.name == args[2]) {
        found.push_back(&e);
      }
    }
    if (found.empty()) args.fail(2, fmt::format("a style of '{}'", args[1]));
  } else {
    for (const auto& e : registry.all()) {
      if (e.name == args[1]) found.push_back(&e);
    }
  }
  if (found.empty()) {
    std::vector<std::string> names;
    for (const auto& e : registry.all()) names.push_back(e.name);
    const auto near = nearestName(args[1], names);
    args.failWith(1, fmt::format("no command or style named '{}'{}", args[1],
                                 near ? " (did you mean '" + *near + "'?)" : ""));
  }
  std::string text;
  for (const Entry* e : found) text += (text.empty() ? "" : "\n") + describe(registry, *e);
  text.pop_back();
  session.log().toScreen(text);
}
}  // namespace

Entry helpEntry() {
  return {EntryKind::Command,
          "help",
          "explain a command or style",
          "help [COMMAND|STYLE]",
          R"help(Without arguments, lists every command and style with a one-line summary. With a
name, prints that command's or style's usage, every argument and keyword, and an example;
`help pair_style sph` names the style of a given command when a name is ambiguous. TAB
completes the names in the interactive shell.

LAMMPS has no help command: its documentation is a separate manual. Here the
reference is built in (sph -h NAME, and sph -h markdown writes all of it).

Examples:
  help
  help pair_style
  help sph)help",
          run};
}

}  // namespace sph::commands
