// The one list of sph's commands and styles. Dispatch, `help`, `sph -h` and TAB completion
// all read the registry built here; tests check it against the files in commands/.
#include "commands/commands.h"

namespace sph {

const Registry& commandRegistry() {
  static const Registry registry = [] {
    Registry r;
    for (auto make : {
             // commands
             commands::clearEntry,
             commands::echoEntry,
             commands::exitEntry,
             commands::helpEntry,
             commands::ifEntry,
             commands::includeEntry,
             commands::infoEntry,
             commands::jumpEntry,
             commands::labelEntry,
             commands::logEntry,
             commands::nextEntry,
             commands::pairStyleEntry,
             commands::printEntry,
             commands::quitEntry,
             commands::shellEntry,
             commands::variableEntry,
             // pair styles
             commands::pairSphEntry,
         }) {
      r.add(make());
    }
    return r;
  }();
  return registry;
}

}  // namespace sph
