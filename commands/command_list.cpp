// The registry of every command and style, built from the list in command_list.h. Dispatch,
// `help`, `sph -h`, the reference and TAB completion all read it.
#include "commands/commands.h"

namespace sph {

const Registry& commandRegistry() {
  static const Registry registry = [] {
    Registry r;
    const auto command = [&r](Entry entry, RestartRole role) {
      entry.restart = role;
      r.add(std::move(entry));
    };
#define SPH_COMMAND(factory, role) command(commands::factory(), RestartRole::role);
#define SPH_STYLE(factory) r.add(commands::factory());
#include "commands/command_list.h"
#undef SPH_COMMAND
#undef SPH_STYLE
    return r;
  }();
  return registry;
}

}  // namespace sph
