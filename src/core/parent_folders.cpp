#include "core/parent_folders.h"

#include <filesystem>
#include <system_error>

namespace sph {

std::optional<FolderError> createParentFolders(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return std::nullopt;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) return FolderError{parent.string(), ec.message()};
  return std::nullopt;
}

}  // namespace sph
