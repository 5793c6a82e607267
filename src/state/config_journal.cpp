#include "state/config_journal.h"

#include <algorithm>

namespace sph {

void ConfigJournal::dropDefinitions(std::string_view command, const std::string& id) {
  std::erase_if(entries_, [&](const std::vector<std::string>& e) {
    return e.size() >= 2 && e[0] == command && e[1] == id;
  });
}

void ConfigJournal::record(const std::vector<std::string>& words, RestartRole role) {
  if (words.empty()) return;
  const std::string& command = words[0];
  if (words.size() >= 2 && command == "unfix") return dropDefinitions("fix", words[1]);
  if (words.size() >= 2 && command == "uncompute") return dropDefinitions("compute", words[1]);
  if (words.size() >= 2 && command == "undump") {
    dropDefinitions("dump", words[1]);
    return dropDefinitions("dump_modify", words[1]);
  }
  if (role == RestartRole::Replayed || role == RestartRole::Scene) entries_.push_back(words);
}

}  // namespace sph
