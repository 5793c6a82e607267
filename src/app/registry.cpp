#include "app/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/nearest_name.h"

namespace sph {

std::string_view entryKindName(EntryKind kind) {
  switch (kind) {
    case EntryKind::Command:
      return "command";
    case EntryKind::PairStyle:
      return "pair style";
    case EntryKind::FixStyle:
      return "fix style";
    case EntryKind::RegionStyle:
      return "region style";
    case EntryKind::DumpStyle:
      return "dump style";
    case EntryKind::ComputeStyle:
      return "compute style";
  }
  return "entry";
}

std::string_view styleCommand(EntryKind kind) {
  switch (kind) {
    case EntryKind::Command:
      return "";
    case EntryKind::PairStyle:
      return "pair_style";
    case EntryKind::FixStyle:
      return "fix";
    case EntryKind::RegionStyle:
      return "region";
    case EntryKind::DumpStyle:
      return "dump";
    case EntryKind::ComputeStyle:
      return "compute";
  }
  return "";
}

void Registry::add(Entry entry) {
  if (find(entry.kind, entry.name)) {
    throw std::logic_error("registry: duplicate " + std::string(entryKindName(entry.kind)) + " '" +
                           entry.name + "'");
  }
  if (entry.summary.empty() || entry.usage.empty() || entry.help.empty() || !entry.run) {
    throw std::logic_error("registry: " + std::string(entryKindName(entry.kind)) + " '" +
                           entry.name + "' lacks a summary, usage, help or handler");
  }
  if ((entry.kind == EntryKind::Command) != entry.restart.has_value()) {
    throw std::logic_error("registry: " + std::string(entryKindName(entry.kind)) + " '" +
                           entry.name + "' " +
                           (entry.restart ? "has a restart role" : "lacks a restart role"));
  }
  entries_.push_back(std::move(entry));
}

const Entry* Registry::find(EntryKind kind, std::string_view name) const {
  for (const auto& e : entries_) {
    if (e.kind == kind && e.name == name) return &e;
  }
  return nullptr;
}

std::vector<const Entry*> Registry::entries(EntryKind kind) const {
  std::vector<const Entry*> out;
  for (const auto& e : entries_) {
    if (e.kind == kind) out.push_back(&e);
  }
  return out;
}

std::vector<std::string> Registry::names(EntryKind kind) const {
  std::vector<std::string> out;
  for (const auto* e : entries(kind)) out.push_back(e->name);
  return out;
}

std::string Registry::suggestion(EntryKind kind, std::string_view name) const {
  const auto nearest = nearestName(name, names(kind));
  return nearest ? " (did you mean '" + *nearest + "'?)" : "";
}

std::string registryListing(const Registry& registry) {
  std::string out;
  for (EntryKind kind : {EntryKind::Command, EntryKind::PairStyle, EntryKind::FixStyle,
                         EntryKind::RegionStyle, EntryKind::DumpStyle, EntryKind::ComputeStyle}) {
    auto entries = registry.entries(kind);
    if (entries.empty()) continue;
    std::sort(entries.begin(), entries.end(),
              [](const Entry* a, const Entry* b) { return a->name < b->name; });
    out += fmt::format("\n{}s:\n", entryKindName(kind));
    for (const auto* e : entries) out += fmt::format("  {:<22} {}\n", e->name, e->summary);
  }
  return out;
}

}  // namespace sph
