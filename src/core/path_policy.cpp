#include "core/path_policy.h"

#include <atomic>
#include <filesystem>

namespace sph {

namespace {
std::atomic<bool> confined{false};
}

void setFilesConfined(bool on) {
  confined = on;
}
bool filesConfined() {
  return confined;
}

std::optional<std::string> pathRefusal(std::string_view path) {
  if (!confined) return std::nullopt;
  const std::filesystem::path p{std::string(path)};
  bool escapes = p.empty() || p.has_root_path();
  for (const auto& part : p) escapes = escapes || part == "..";
  if (!escapes) return std::nullopt;
  return std::string("-safe allows only relative paths below the working folder, without '..'");
}

}  // namespace sph
