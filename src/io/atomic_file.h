#pragma once
#include <string>
#include <string_view>

namespace sph {

// Writes `text` to `path` so that `path` only ever holds a complete file: into a temporary
// file beside it (PATH.tmp.PID), flushed to the disk (fsync), then renamed over `path`; on any
// failure the temporary file is removed and `path` is left as it was. Creates missing parent
// folders. Throws RunError "cannot write 'PATH': REASON".
void writeFileAtomically(const std::string& path, std::string_view text);

// Appends `text` to `path` (created if missing). A failed write (a full disk) truncates the
// file back to its length before, so it holds only whole appended pieces; a crash during the
// write can still leave a partial last piece. Throws RunError as above.
void appendToFile(const std::string& path, std::string_view text);

}  // namespace sph
