#pragma once
// One factory per command or style file in commands/; command_list.cpp registers them all.
#include "app/registry.h"

namespace sph {
struct OutputField;
struct DumpVtuParams;
struct DumpCustomParams;
}  // namespace sph

namespace sph::commands {

#define SPH_COMMAND(factory, role) Entry factory();
#define SPH_STYLE(factory) Entry factory();
#include "commands/command_list.h"
#undef SPH_COMMAND
#undef SPH_STYLE

// Shared by `dump`, its styles, `write_dump` and `compute reduce` (dump.cpp, dump_vtu.cpp,
// dump_custom.cpp): N (word i) as a positive int; one per-particle field or c_ID of a
// per-particle compute (word i; 3-vectors only with `vectors`); the words from FILE on.
int dumpEvery(const Args& args, size_t i);
OutputField parseDumpField(const Session& session, const Args& args, size_t i, bool vectors);
DumpVtuParams parseDumpVtu(const Session& session, const Args& args, size_t fileWord, bool series);
DumpCustomParams parseDumpCustom(const Session& session, const Args& args, size_t fileWord);
// What parseDumpField takes, for help texts: the particle fields (and 3-vectors where
// `vectors`), xs ys zs, xu yu zu and c_ID, as lines indented by 10.
std::string dumpFieldHelp(bool vectors);

}  // namespace sph::commands
