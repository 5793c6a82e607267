#include "core/output_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/parent_folders.h"
#include "core/path_policy.h"

namespace sph {

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw RunError(fmt::format("cannot write '{}': {}", path, reason));
}

// What a path names now, and so how it is written.
enum class TargetKind {
  File,       // missing or a regular file: replaced through a temporary file
  Stream,     // a character device, FIFO or socket: written directly
  OwnStream,  // a regular file that is our own stdout or stderr: appended to
};

struct Target {
  TargetKind kind;
  std::string path;  // where to write: the file a symbolic link leads to
  mode_t mode = 0;
};

bool isOwnStandardStream(const struct stat& file) {
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && st.st_dev == file.st_dev && st.st_ino == file.st_ino) return true;
  }
  return false;
}

// Follows a chain of symbolic links that ends in nothing (a link to a file not written yet) to
// the path that will be created. A path that is no link comes back as it is.
std::string danglingLinkTarget(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p = path;
  for (int hop = 0; hop < 40; ++hop) {  // the kernel's own limit on nested links
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    std::string link(PATH_MAX, '\0');
    const ssize_t n = ::readlink(p.c_str(), link.data(), link.size());
    if (n < 0) break;
    link.resize(static_cast<size_t>(n));
    p = fs::path(link).is_absolute() ? fs::path(link) : p.parent_path() / link;
  }
  return p.string();
}

Target classify(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {TargetKind::File, danglingLinkTarget(path)};
  if (S_ISDIR(st.st_mode)) fail(path, "it is a folder");
  if (S_ISBLK(st.st_mode)) {
    fail(path, "it is a block device (sph writes files, character devices, FIFOs and sockets)");
  }
  if (!S_ISREG(st.st_mode)) return {TargetKind::Stream, path, st.st_mode};
  if (isOwnStandardStream(st)) return {TargetKind::OwnStream, path, st.st_mode};
  char* real = ::realpath(path.c_str(), nullptr);
  Target target{TargetKind::File, real ? real : path, st.st_mode};
  std::free(real);
  return target;
}

int connectSocket(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) fail(path, "the socket's path is too long");
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail(path, std::strerror(errno));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int error = errno;
    ::close(fd);
    fail(path, std::strerror(error));
  }
  return fd;
}

// Opens a device, FIFO, socket or our own redirected output for writing in place.
int openInPlace(const std::string& path, const Target& target) {
  // Screen output buffered so far goes first: the target may be our own stdout.
  std::fflush(nullptr);
  if (S_ISSOCK(target.mode)) return connectSocket(path);
  if (target.kind == TargetKind::OwnStream) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) fail(path, std::strerror(errno));
    return fd;
  }
  // Non-blocking, so that a FIFO without a reader is an error (ENXIO) rather than a wait
  // forever; the writes themselves block as usual.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0 && errno == ENXIO && S_ISFIFO(target.mode)) {
    fail(path, "no process is reading this FIFO");
  }
  if (fd < 0) fail(path, std::strerror(errno));
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int error = errno;
    ::close(fd);
    fail(path, std::strerror(error));
  }
  return fd;
}

void refuseConfined(const std::string& path) {
  if (const auto why = pathRefusal(path)) fail(path, *why);
}

// Creates the folders above `file`; errors name `path`, the name the user gave.
void makeFolders(const std::string& path, const std::string& file) {
  if (const auto e = createParentFolders(file)) {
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

void writeInPlace(const std::string& path, const Target& target, std::string_view text) {
  const int fd = openInPlace(path, target);
  int error = writeAll(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(path, std::strerror(error));
}
}  // namespace

void writeOutputFile(const std::string& path, std::string_view text) {
  refuseConfined(path);
  const Target target = classify(path);
  if (target.kind != TargetKind::File) return writeInPlace(path, target, text);
  makeFolders(path, target.path);
  const std::string temporary = fmt::format("{}.tmp.{}", target.path, ::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, std::strerror(errno));
  int error = writeAll(fd, text);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temporary.c_str(), target.path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail(path, std::strerror(error));
  }
}

void appendOutputFile(const std::string& path, std::string_view text, bool sync) {
  refuseConfined(path);
  const Target target = classify(path);
  if (target.kind != TargetKind::File) return writeInPlace(path, target, text);
  makeFolders(path, target.path);
  const int fd = ::open(target.path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, std::strerror(errno));
  struct stat before {};
  const bool sized = ::fstat(fd, &before) == 0;
  int error = writeAll(fd, text);
  if (error == 0 && sync && ::fsync(fd) != 0) error = errno;
  if (error != 0 && sized) (void)!::ftruncate(fd, before.st_size);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(path, std::strerror(error));
}

std::FILE* openOutputStream(const std::string& path, bool append) {
  refuseConfined(path);
  const Target target = classify(path);
  int fd = -1;
  if (target.kind != TargetKind::File) {
    fd = openInPlace(path, target);
  } else {
    fd = ::open(target.path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC),
                0666);
    if (fd < 0) fail(path, std::strerror(errno));
  }
  std::FILE* f = ::fdopen(fd, append ? "a" : "w");
  if (!f) {
    const int error = errno;
    ::close(fd);
    fail(path, std::strerror(error));
  }
  return f;
}

void ignoreBrokenPipes() {
  std::signal(SIGPIPE, SIG_IGN);
}

}  // namespace sph
