#include "shell/completion.h"

#include <algorithm>
#include <sstream>

#include "app/session.h"
#include "output/particle_fields.h"
#include "output/thermo.h"

namespace sph {

namespace {
std::vector<std::string> splitOnSpace(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

void addStyles(const Registry& registry, EntryKind kind, std::vector<std::string>& out) {
  for (const auto& name : registry.names(kind)) out.push_back(name);
}

template <typename List>
std::vector<std::string> idsOf(const List& list) {
  std::vector<std::string> ids;
  for (const auto& item : list) ids.push_back(item->id());
  return ids;
}

// The particle fields a dump or compute reduce takes (3-vectors too where `vectors`) and
// LAMMPS's scaled and unwrapped coordinates.
void appendFields(bool vectors, std::vector<std::string>& out) {
  for (const ParticleFieldInfo& f : particleFields()) {
    if (f.components == 1 || vectors) out.emplace_back(f.name);
  }
  for (std::string_view c : coordinateFieldNames()) out.emplace_back(c);
}

std::vector<std::string> regionIds(const System& system) {
  std::vector<std::string> ids;
  for (const auto& [id, region] : system.regions) ids.push_back(id);
  return ids;
}
}  // namespace

Completion completeWord(const Session& session, std::string_view lineBefore,
                        std::string_view partial) {
  Completion result;
  std::vector<std::string> all;
  const Registry& registry = session.registry();
  std::string prefix;  // put in front of each candidate (v_)
  std::string_view stem = partial;

  if (lineBefore.size() >= 2 && lineBefore.substr(lineBefore.size() - 2) == "${") {
    all = session.variables().names();
    result.appendAfter = '}';
  } else if (partial.substr(0, 2) == "v_") {
    all = session.variables().names();
    prefix = "v_";
    stem = partial.substr(2);
  } else if (partial.substr(0, 2) == "c_") {
    all = idsOf(session.system().computes);
    prefix = "c_";
    stem = partial.substr(2);
  } else if (partial.substr(0, 2) == "f_") {
    all = idsOf(session.system().fixes);
    prefix = "f_";
    stem = partial.substr(2);
  } else {
    const auto words = splitOnSpace(lineBefore);
    const size_t n = words.size();
    const std::string command = n ? words[0] : "";
    const auto groups = session.system().groups.names();
    if (n == 0) {
      addStyles(registry, EntryKind::Command, all);
    } else if (command == "pair_style" && n == 1) {
      addStyles(registry, EntryKind::PairStyle, all);
    } else if ((command == "fix" || command == "dump" || command == "compute") && n == 2) {
      all = groups;
    } else if (command == "fix" && n == 3) {
      addStyles(registry, EntryKind::FixStyle, all);
    } else if (command == "dump" && n == 3) {
      addStyles(registry, EntryKind::DumpStyle, all);
    } else if (command == "compute" && n == 3) {
      addStyles(registry, EntryKind::ComputeStyle, all);
    } else if (command == "region" && n == 2) {
      addStyles(registry, EntryKind::RegionStyle, all);
      all.emplace_back("delete");  // region ID delete
    } else if (command == "help" && n == 1) {
      for (const auto& e : registry.all()) all.push_back(e.name);
    } else if ((command == "variable" && n == 1) || command == "next") {
      all = session.variables().names();
    } else if (command == "variable" && n == 2) {
      all = {"index", "loop", "equal", "string", "atom", "delete"};
    } else if ((command == "group" || command == "velocity" || command == "write_dump") && n == 1) {
      all = groups;
    } else if (command == "group" && n == 2) {
      all = {"type", "id", "region", "subtract", "union", "intersect", "empty", "clear", "delete"};
    } else if ((command == "group" && n >= 3 &&
                (words[2] == "subtract" || words[2] == "union" || words[2] == "intersect")) ||
               words[n - 1] == "group") {
      // group A union B C..., set group G, delete_atoms group G
      all = groups;
    } else if (command == "set" && n == 1) {
      all = {"atom", "type", "group", "region"};
    } else if (command == "delete_atoms" && n == 1) {
      all = {"region", "group"};
    } else if (command == "write_dump" && n == 2) {
      addStyles(registry, EntryKind::DumpStyle, all);
    } else if (command == "compute_modify" && n == 1) {
      all = {"thermo_temp"};  // the only compute compute_modify takes
    } else if (command == "compute" && n == 4 && words[3] == "reduce") {
      all = {"sum", "min", "max", "ave"};
    } else if (command == "compute" && n == 5 && words[3] == "reduce") {
      appendFields(false, all);
    } else if (command == "region" && n >= 4 && (words[2] == "union" || words[2] == "intersect")) {
      all = regionIds(session.system());
    } else if (command == "unfix" && n == 1) {
      all = idsOf(session.system().fixes);
    } else if ((command == "undump" || command == "dump_modify") && n == 1) {
      all = idsOf(session.system().dumps);
    } else if (command == "uncompute" && n == 1) {
      all = idsOf(session.system().computes);
    } else if (n >= 1 && (words[n - 1] == "region" || (command == "create_box" && n == 2) ||
                          (command == "fix" && n == 4 && words[3] == "wall/region/sph"))) {
      all = regionIds(session.system());
    } else if (command == "thermo_style" && n == 1) {
      all = {"one", "custom"};
    } else if (command == "thermo_style" && n >= 2 && words[1] == "custom") {
      for (std::string_view k : thermoKeywordNames()) all.emplace_back(k);
    } else if ((command == "dump" && n >= 6 && (words[3] == "custom" || words[3] == "vtu")) ||
               (command == "write_dump" && n >= 4)) {
      // The fields of dump custom and vtu (vtu's 3-vectors too), also after write_dump.
      appendFields(words[command == "dump" ? 3 : 2] == "vtu", all);
    } else if (command == "info" && n == 1) {
      all = {"system", "particles", "fixes", "pairs", "variables"};
    } else if (command == "echo" && n == 1) {
      all = {"none", "screen", "log", "both"};
    } else if ((n == 1 && (command == "include" || command == "log" || command == "jump" ||
                           command == "read_data" || command == "read_restart" ||
                           command == "write_data" || command == "write_restart")) ||
               (command == "write_dump" && n == 3) || (command == "restart" && n >= 2) ||
               (command == "dump" && n == 5)) {
      result.wantsFileName = true;
      if (command == "jump") all = {"SELF"};
    }
  }
  for (const auto& candidate : all) {
    if (candidate.compare(0, stem.size(), stem) == 0)
      result.candidates.push_back(prefix + candidate);
  }
  std::sort(result.candidates.begin(), result.candidates.end());
  result.candidates.erase(std::unique(result.candidates.begin(), result.candidates.end()),
                          result.candidates.end());
  return result;
}

}  // namespace sph
