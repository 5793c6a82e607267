#include "io/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "io/parent_folders.h"
#include "io/path_policy.h"

namespace sph {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw RunError(fmt::format("cannot write '{}': {}", path, reason));
}

void makeFolders(const std::string& path) {
  if (const auto why = pathRefusal(path)) fail(path, *why);
  if (const auto e = createParentFolders(path)) {
    fail(path, fmt::format("cannot create folder '{}': {}", e->folder, e->reason));
  }
}

// Writes all of text to fd; the errno of the failure otherwise (0: fine).
int writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}
}  // namespace

void writeFileAtomically(const std::string& path, std::string_view text) {
  makeFolders(path);
  const std::string temporary = fmt::format("{}.tmp.{}", path, ::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, std::strerror(errno));
  int error = writeAll(fd, text);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail(path, std::strerror(error));
  }
}

void appendToFile(const std::string& path, std::string_view text) {
  makeFolders(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, std::strerror(errno));
  struct stat before {};
  const bool sized = ::fstat(fd, &before) == 0;
  int error = writeAll(fd, text);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (error != 0 && sized) (void)!::ftruncate(fd, before.st_size);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(path, std::strerror(error));
}

}  // namespace sph
