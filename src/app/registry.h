#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "state/restart_role.h"

namespace sph {

class Session;
class Args;

// What a registry entry is: a command typed first on a line, or a style named by one.
enum class EntryKind { Command, PairStyle, FixStyle, RegionStyle, DumpStyle, ComputeStyle };

// "command", "pair style", ... for messages and help.
std::string_view entryKindName(EntryKind kind);
// The command that names styles of this kind: "pair_style", "fix", "region", "dump", "compute".
std::string_view styleCommand(EntryKind kind);

// One command or style: everything dispatch, help, `sph -h` and completion need. The handler
// parses and validates all its words into a typed parameter struct before it changes state.
struct Entry {
  EntryKind kind = EntryKind::Command;
  std::string name;
  std::string summary;  // one line
  std::string usage;    // the syntax, e.g. "print \"TEXT\" [file F] [append F] [screen no]"
  std::string help;     // long help: every argument and keyword, and an example
  void (*run)(Session& session, const Args& args) = nullptr;
  // A pair style's pair_coeff: reads the words after I J into the pair style (LAMMPS's styles,
  // which take their coefficients there) and returns whether the types interact (not after
  // LAMMPS's `none`); nullptr for a style that takes none.
  bool (*coeff)(Session& session, const Args& args) = nullptr;
  // A command's restart role, given where it is listed (commands/command_list.h); a style has
  // none (its command's role covers it).
  std::optional<RestartRole> restart = std::nullopt;
};

// The one list of commands and styles.
class Registry {
 public:
  // Throws std::logic_error on a duplicate name of the same kind, an entry without help, or a
  // command without a restart role (a style with one).
  void add(Entry entry);
  const Entry* find(EntryKind kind, std::string_view name) const;
  std::vector<const Entry*> entries(EntryKind kind) const;
  const std::vector<Entry>& all() const { return entries_; }
  std::vector<std::string> names(EntryKind kind) const;
  // " (did you mean 'x'?)" or "" for an unknown name.
  std::string suggestion(EntryKind kind, std::string_view name) const;

 private:
  std::vector<Entry> entries_;
};

// Every entry with its summary, grouped by kind: for `help` and `sph -h`.
std::string registryListing(const Registry& registry);

// The registry with every command and style of sph (commands/command_list.cpp).
const Registry& commandRegistry();

}  // namespace sph
