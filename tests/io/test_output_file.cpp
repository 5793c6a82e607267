// Files are replaced whole or not at all, and appended by whole pieces; links are written
// through, devices, FIFOs and sockets in place; a failed write names the path and the reason.
// (tests/output/test_output_targets.cpp runs every writing command against the same targets.)
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/output_file.h"

namespace fs = std::filesystem;
using namespace sph;

namespace {
// A folder of this test's own: ctest runs test cases side by side.
fs::path freshDir(const std::string& test) {
  const fs::path dir = fs::temp_directory_path() / ("sph_test_output_file_" + test);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void appendTo(const std::string& path, std::string_view text) {
  appendOutputFile(path, text);
}

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

template <typename Write>
std::string errorOf(Write write, const std::string& path, std::string_view text = "text\n") {
  try {
    write(path, text);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("writeOutputFile replaces a file whole and leaves nothing else", "[io]") {
  const fs::path dir = freshDir("replace");
  const fs::path file = dir / "sub" / "out.txt";
  writeOutputFile(file.string(), "first\n");
  CHECK(read(file) == "first\n");
  writeOutputFile(file.string(), std::string(1 << 20, 'x'));
  CHECK(read(file) == std::string(1 << 20, 'x'));
  CHECK(entries(file.parent_path()) == 1);  // no temporary file left behind
}

TEST_CASE("a failed atomic write leaves the target as it was and no temporary file", "[io]") {
  const fs::path dir = freshDir("failed");
  const fs::path target = dir / "taken";
  fs::create_directories(target / "inside");  // rename cannot replace a non-empty folder
  const std::string error = errorOf(writeOutputFile, target.string());
  CHECK(error == "cannot write '" + target.string() + "': it is a folder");
  CHECK(error.rfind("cannot write '" + target.string() + "': ", 0) == 0);
  CHECK(error.size() > target.string().size() + 17);  // a reason follows
  CHECK(fs::is_directory(target / "inside"));
  CHECK(entries(dir) == 1);
  CHECK(errorOf(writeOutputFile, "/proc/nonexistent/x.txt") ==
        "cannot write '/proc/nonexistent/x.txt': cannot create folder '/proc/nonexistent': No "
        "such file or directory");
}

TEST_CASE("appendOutputFile grows a file, and a full disk is an error naming the path", "[io]") {
  const fs::path dir = freshDir("append");
  const fs::path file = dir / "series.txt";
  appendOutputFile(file.string(), "a\n");
  appendOutputFile(file.string(), "b\n");
  CHECK(read(file) == "a\nb\n");
  // /dev/full fails every write with ENOSPC, as a full disk does.
  CHECK(errorOf(appendTo, "/dev/full") == "cannot write '/dev/full': No space left on device");
}

namespace {
bool isLink(const fs::path& p) {
  return fs::is_symlink(fs::symlink_status(p));
}
}  // namespace

TEST_CASE("a symbolic link is written through and stays a link", "[io]") {
  const fs::path dir = freshDir("link");
  fs::create_directories(dir / "data");
  fs::create_symlink("data/target.txt", dir / "relative");       // relative, target missing
  fs::create_symlink(dir / "data/other.txt", dir / "absolute");  // absolute
  writeOutputFile((dir / "relative").string(), "one\n");
  writeOutputFile((dir / "absolute").string(), "two\n");
  writeOutputFile((dir / "absolute").string(), "three\n");  // the target exists now
  appendTo((dir / "relative").string(), "more\n");
  CHECK(isLink(dir / "relative"));
  CHECK(isLink(dir / "absolute"));
  CHECK(read(dir / "data/target.txt") == "one\nmore\n");
  CHECK(read(dir / "data/other.txt") == "three\n");
  CHECK(entries(dir / "data") == 2);
}

TEST_CASE("a character device is written in place, never replaced", "[io]") {
  // /dev/null takes everything; /dev/full refuses every write as a full disk does.
  writeOutputFile("/dev/null", "text\n");
  appendTo("/dev/null", "text\n");
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(errorOf(writeOutputFile, "/dev/full") ==
        "cannot write '/dev/full': No space left on device");
  CHECK(fs::is_character_file("/dev/full"));
}

TEST_CASE("a FIFO is written in place: whole to a reader, an error without one", "[io]") {
  ignoreBrokenPipes();
  const fs::path dir = freshDir("fifo");
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(errorOf(writeOutputFile, fifo.string()) ==
        "cannot write '" + fifo.string() + "': no process is reading this FIFO");
  CHECK(errorOf(appendTo, fifo.string()) ==
        "cannot write '" + fifo.string() + "': no process is reading this FIFO");

  // A reader that takes everything: the content arrives whole (more than a pipe's buffer).
  const std::string text(1 << 20, 'x');
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);  // blocks until the writer opens
    std::stringstream all;
    all << in.rdbuf();
    received = all.str();
  });
  std::string error;
  for (int tries = 0; tries < 1000; ++tries) {  // until the reader has opened its end
    error = errorOf(writeOutputFile, fifo.string(), text);
    if (error.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  reader.join();
  CHECK(error.empty());
  CHECK(received == text);

  // A reader that leaves after one byte: EPIPE, not death by SIGPIPE.
  const int in = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(in >= 0);
  std::thread leaver([in] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    char byte;
    (void)!::read(in, &byte, 1);
    ::close(in);
  });
  error = errorOf(writeOutputFile, fifo.string(), text);
  leaver.join();
  CHECK(error == "cannot write '" + fifo.string() + "': Broken pipe");
  CHECK(fs::is_fifo(fifo));
  CHECK(entries(dir) == 1);
}

TEST_CASE("a socket is written in place", "[io]") {
  const fs::path dir = freshDir("socket");
  const fs::path path = dir / "socket";
  const int server = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  REQUIRE(::bind(server, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
  REQUIRE(::listen(server, 1) == 0);
  std::string received;
  std::thread reader([&] {
    const int client = ::accept(server, nullptr, nullptr);
    char buffer[4096];
    for (ssize_t n; (n = ::read(client, buffer, sizeof buffer)) > 0;) received.append(buffer, n);
    ::close(client);
  });
  writeOutputFile(path.string(), "over the socket\n");
  reader.join();
  ::close(server);
  CHECK(received == "over the socket\n");
  CHECK(fs::is_socket(path));
}

TEST_CASE("a folder and a block device are refused", "[io]") {
  const fs::path dir = freshDir("refused");
  CHECK(errorOf(writeOutputFile, dir.string()) ==
        "cannot write '" + dir.string() + "': it is a folder");
  if (::geteuid() != 0) return;  // mknod needs root
  const fs::path block = dir / "block";
  REQUIRE(::mknod(block.c_str(), S_IFBLK | 0600, makedev(7, 200)) == 0);  // a loop device
  CHECK(errorOf(writeOutputFile, block.string()) ==
        "cannot write '" + block.string() +
            "': it is a block device (sph writes files, character devices, FIFOs and sockets)");
  CHECK(fs::is_block_file(block));
}
