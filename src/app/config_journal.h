#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sph {

// What a command leaves in the state, as restart files see it.
enum class RestartRole {
  Replayed,  // configures styles, fixes, outputs, settings: recorded and replayed on read
  Scene,     // creates the box and particles (create_box, read_data): the file's scene
             // (box, types, masses, groups, particles) is loaded where it stood
  InScene,   // changes only what the scene snapshot holds (particles, groups, masses)
  Stateless  // leaves nothing a restart needs (output, flow control, run, variables*)
};
// * variables, step, time and the time step are written to restart files directly.

// The role of a registered command; throws std::logic_error for a name not in the table (a
// test checks that every command of the registry is in it).
RestartRole restartRole(std::string_view command);

// The configuration commands of the current scene, in the order given, as the words they had
// after `$` substitution: what read_restart replays to rebuild the styles, fixes, computes,
// dumps and settings before it loads the particles and the rest. `clear` empties it. Only
// commands that succeeded are recorded.
class ConfigJournal {
 public:
  // Records a command that just succeeded. Deleting an ID (unfix, uncompute, undump) drops
  // that ID's earlier definitions instead of being recorded, so the journal never replays a
  // definition whose group or compute has gone since.
  void record(const std::vector<std::string>& words);
  const std::vector<std::vector<std::string>>& entries() const { return entries_; }
  void assign(std::vector<std::vector<std::string>> entries) { entries_ = std::move(entries); }
  void clear() { entries_.clear(); }

 private:
  void dropDefinitions(std::string_view command, const std::string& id);
  std::vector<std::vector<std::string>> entries_;
};

}  // namespace sph
