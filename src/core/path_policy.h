#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace sph {

// Under `sph -safe` (and in the fuzzing harness) scripts may read and write files only below
// the working folder: relative paths without a '..' component. It keeps a script from
// elsewhere away from the rest of the file system; a symbolic link inside the working folder
// still leads where it points (the folder is the caller's to trust). Process-wide, like the
// working folder itself.
void setFilesConfined(bool on);
bool filesConfined();

// Why `path` may not be opened now ("-safe allows ..."), or nullopt.
std::optional<std::string> pathRefusal(std::string_view path);

}  // namespace sph
