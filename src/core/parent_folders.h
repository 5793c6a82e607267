#pragma once
#include <optional>
#include <string>

namespace sph {

// Why the folders above a file could not be created: the folder and the system's reason.
struct FolderError {
  std::string folder;
  std::string reason;
};

// Creates the missing folders above `file` (none for a bare file name), as every writer of
// output does; nullopt when they exist afterwards.
std::optional<FolderError> createParentFolders(const std::string& file);

}  // namespace sph
