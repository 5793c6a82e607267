#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "state/restart_role.h"

namespace sph {

// The configuration commands of the current scene, in the order given, as the words they had
// after `$` substitution: what read_restart replays to rebuild the styles, fixes, computes,
// dumps and settings before it loads the particles and the rest. `clear` empties it. Only
// commands that succeeded are recorded.
class ConfigJournal {
 public:
  // Records a command that just succeeded. Deleting an ID (unfix, uncompute, undump) drops
  // that ID's earlier definitions instead of being recorded, so the journal never replays a
  // definition whose group or compute has gone since.
  // Only Replayed and Scene commands are kept (`role` is the command's registry entry's).
  void record(const std::vector<std::string>& words, RestartRole role);
  const std::vector<std::vector<std::string>>& entries() const { return entries_; }
  void assign(std::vector<std::vector<std::string>> entries) { entries_ = std::move(entries); }
  void clear() { entries_.clear(); }

 private:
  void dropDefinitions(std::string_view command, const std::string& id);
  std::vector<std::vector<std::string>> entries_;
};

}  // namespace sph
