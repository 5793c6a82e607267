// pair_style STYLE ARGS...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "a pair style and its arguments");
  const Registry& registry = session.registry();
  const Entry* style = registry.find(EntryKind::PairStyle, args[1]);
  if (!style) {
    args.failWith(1, fmt::format("unknown pair style '{}'{}", args[1],
                                 registry.suggestion(EntryKind::PairStyle, args[1])));
  }
  style->run(session, args.withContext("pair_style " + args[1]));
}
}  // namespace

Entry pairStyleEntry() {
  return {EntryKind::Command,
          "pair_style",
          "choose the particle interaction",
          "pair_style STYLE ARGS...",
          R"help(Chooses how particles interact and with which parameters; `help pair_style STYLE`
explains a style's arguments. A new pair_style replaces the previous one. The pair style
`sph` is the SPH force and density engine.

Example:
  pair_style sph wendland 0.001 artVisc 1e-4 0 1484. 1e-8)help",
          run};
}

}  // namespace sph::commands
