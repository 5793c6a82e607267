#include "app/config_journal.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace sph {

RestartRole restartRole(std::string_view command) {
  static const std::map<std::string_view, RestartRole> roles = {
      // Replayed in order: each one's effect may depend on those before it (lattice units of
      // regions, groups of fixes, computes of dumps and thermo).
      {"units", RestartRole::Replayed},
      {"dimension", RestartRole::Replayed},
      {"processors", RestartRole::Stateless},
      {"newton", RestartRole::Stateless},
      {"atom_modify", RestartRole::Stateless},
      {"communicate", RestartRole::Stateless},
      {"comm_modify", RestartRole::Stateless},
      {"balance", RestartRole::Stateless},
      {"boundary", RestartRole::Replayed},
      {"atom_style", RestartRole::Replayed},
      {"lattice", RestartRole::Replayed},
      {"region", RestartRole::Replayed},
      {"pair_style", RestartRole::Replayed},
      {"pair_coeff", RestartRole::Replayed},
      {"fix", RestartRole::Replayed},
      {"unfix", RestartRole::Replayed},
      {"compute", RestartRole::Replayed},
      {"uncompute", RestartRole::Replayed},
      {"dump", RestartRole::Replayed},
      {"dump_modify", RestartRole::Replayed},
      {"undump", RestartRole::Replayed},
      {"thermo", RestartRole::Replayed},
      {"thermo_style", RestartRole::Replayed},
      {"thermo_modify", RestartRole::Replayed},
      {"compute_modify", RestartRole::Replayed},
      {"timestep", RestartRole::Replayed},
      {"neighbor", RestartRole::Replayed},
      {"neigh_modify", RestartRole::Replayed},
      {"restart", RestartRole::Replayed},
      {"create_box", RestartRole::Scene},
      {"read_data", RestartRole::Scene},
      {"create_atoms", RestartRole::InScene},
      {"delete_atoms", RestartRole::InScene},
      {"mass", RestartRole::InScene},
      {"set", RestartRole::InScene},
      {"group", RestartRole::InScene},
      {"velocity", RestartRole::InScene},
      {"clear", RestartRole::Stateless},
      {"echo", RestartRole::Stateless},
      {"exit", RestartRole::Stateless},
      {"help", RestartRole::Stateless},
      {"if", RestartRole::Stateless},
      {"include", RestartRole::Stateless},
      {"info", RestartRole::Stateless},
      {"jump", RestartRole::Stateless},
      {"label", RestartRole::Stateless},
      {"log", RestartRole::Stateless},
      {"next", RestartRole::Stateless},
      {"print", RestartRole::Stateless},
      {"quit", RestartRole::Stateless},
      {"shell", RestartRole::Stateless},
      {"variable", RestartRole::Stateless},
      {"run", RestartRole::Stateless},
      {"write_data", RestartRole::Stateless},
      {"write_dump", RestartRole::Stateless},
      {"write_restart", RestartRole::Stateless},
      {"read_restart", RestartRole::Stateless},
  };
  const auto it = roles.find(command);
  if (it == roles.end()) {
    throw std::logic_error("restartRole: no restart role for the command '" + std::string(command) +
                           "'");
  }
  return it->second;
}

void ConfigJournal::dropDefinitions(std::string_view command, const std::string& id) {
  std::erase_if(entries_, [&](const std::vector<std::string>& e) {
    return e.size() >= 2 && e[0] == command && e[1] == id;
  });
}

void ConfigJournal::record(const std::vector<std::string>& words) {
  if (words.empty()) return;
  const std::string& command = words[0];
  if (words.size() >= 2 && command == "unfix") return dropDefinitions("fix", words[1]);
  if (words.size() >= 2 && command == "uncompute") return dropDefinitions("compute", words[1]);
  if (words.size() >= 2 && command == "undump") {
    dropDefinitions("dump", words[1]);
    return dropDefinitions("dump_modify", words[1]);
  }
  const RestartRole role = restartRole(command);
  if (role == RestartRole::Replayed || role == RestartRole::Scene) entries_.push_back(words);
}

}  // namespace sph
