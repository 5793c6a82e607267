#pragma once
// One factory per command or style file in commands/; command_list.cpp registers them all.
#include "app/registry.h"

namespace sph::commands {

Entry clearEntry();
Entry echoEntry();
Entry exitEntry();
Entry helpEntry();
Entry ifEntry();
Entry includeEntry();
Entry infoEntry();
Entry jumpEntry();
Entry labelEntry();
Entry logEntry();
Entry nextEntry();
Entry pairStyleEntry();
Entry printEntry();
Entry quitEntry();
Entry shellEntry();
Entry variableEntry();

Entry pairSphEntry();

}  // namespace sph::commands
