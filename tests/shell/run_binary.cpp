#include "shell/run_binary.h"

#include <fcntl.h>
#include <linux/capability.h>
#include <linux/securebits.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace sphtest {

std::string sphBinary() {
  return SPH_BINARY;
}

TempDir::TempDir() {
  char pattern[] = "/tmp/sphtest-XXXXXX";
  if (!mkdtemp(pattern)) {
    throw std::runtime_error(std::string("mkdtemp failed: ") + std::strerror(errno));
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::file(const std::string& name) const {
  return path_ + "/" + name;
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::string full = file(name);
  std::ofstream out(full, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + full);
  return full;
}

std::string TempDir::read(const std::string& name) const {
  const std::string full = file(name);
  std::ifstream in(full, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + full);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool TempDir::exists(const std::string& name) const {
  return std::filesystem::exists(file(name));
}

size_t countOf(const std::string& text, const std::string& needle) {
  if (needle.empty()) return 0;
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

namespace {
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (pipe2(fd, O_CLOEXEC) != 0) {
      throw std::runtime_error(std::string("pipe2 failed: ") + std::strerror(errno));
    }
  }
  ~Pipe() {
    closeEnd(0);
    closeEnd(1);
  }
  void closeEnd(int i) {
    if (fd[i] >= 0) ::close(fd[i]);
    fd[i] = -1;
  }
};

// The child's environment: ours with `overrides` replacing or adding entries.
std::vector<std::string> childEnvironment(
    const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& [key, value] : overrides) replaced |= key == name;
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [key, value] : overrides) env.push_back(key + "=" + value);
  return env;
}

// Root keeps uid 0 but loses every capability, CAP_DAC_OVERRIDE among them; the securebits
// stop exec from giving them back (capabilities(7), "Capabilities and execution of programs by
// root"). Only system calls, so it is safe between fork and exec.
bool dropRootPowers() {
  if (geteuid() != 0) return true;
  if (prctl(PR_SET_SECUREBITS, SECBIT_NOROOT | SECBIT_NOROOT_LOCKED | SECBIT_NO_SETUID_FIXUP |
                                   SECBIT_NO_SETUID_FIXUP_LOCKED) != 0) {
    return false;
  }
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2] = {};
  return syscall(SYS_capset, &header, data) == 0;
}

void writeAll(int fd, const char* text) {
  size_t n = std::strlen(text);
  while (n > 0) {
    const ssize_t w = ::write(fd, text, n);
    if (w <= 0) return;
    text += w;
    n -= static_cast<size_t>(w);
  }
}
}  // namespace

RunResult runProgram(const std::string& program, const std::vector<std::string>& args,
                     const RunOptions& options) {
  // A child that exits before reading all of stdin must not kill the test binary.
  ::signal(SIGPIPE, SIG_IGN);

  RunResult result;
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> argStrings{program};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argStrings) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> envStrings = childEnvironment(options.env);
  std::vector<char*> envp;
  for (auto& e : envStrings) envp.push_back(e.data());
  envp.push_back(nullptr);

  Pipe in, out, err;
  const pid_t pid = fork();
  if (pid < 0) {
    result.err = std::string("fork failed: ") + std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    // dup2 clears close-on-exec on the copies; all other pipe ends close at exec.
    if (dup2(in.fd[0], 0) < 0 || dup2(out.fd[1], 1) < 0 || dup2(err.fd[1], 2) < 0) _exit(127);
    if (!options.dir.empty() && chdir(options.dir.c_str()) != 0) {
      writeAll(2, "runProgram: cannot chdir to ");
      writeAll(2, options.dir.c_str());
      _exit(127);
    }
    if (options.withoutRootPowers && !dropRootPowers()) {
      writeAll(2, "runProgram: cannot give up root's capabilities: ");
      writeAll(2, std::strerror(errno));
      _exit(126);
    }
    execvpe(argv[0], argv.data(), envp.data());
    writeAll(2, "runProgram: cannot exec ");
    writeAll(2, argv[0]);
    writeAll(2, ": ");
    writeAll(2, std::strerror(errno));
    _exit(127);
  }
  in.closeEnd(0);
  out.closeEnd(1);
  err.closeEnd(1);
  if (options.input.empty()) in.closeEnd(1);
  if (in.fd[1] >= 0) fcntl(in.fd[1], F_SETFL, O_NONBLOCK);

  size_t written = 0;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(options.timeoutSeconds * 1e3));
  while (out.fd[0] >= 0 || err.fd[0] >= 0) {
    pollfd fds[3];
    nfds_t n = 0;
    int* owners[3];
    if (in.fd[1] >= 0) fds[n] = {in.fd[1], POLLOUT, 0}, owners[n++] = &in.fd[1];
    if (out.fd[0] >= 0) fds[n] = {out.fd[0], POLLIN, 0}, owners[n++] = &out.fd[0];
    if (err.fd[0] >= 0) fds[n] = {err.fd[0], POLLIN, 0}, owners[n++] = &err.fd[0];
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      result.timedOut = true;
      kill(pid, SIGKILL);
      break;
    }
    const int ready = poll(fds, n, static_cast<int>(left));
    if (ready < 0) {
      if (errno == EINTR) continue;
      kill(pid, SIGKILL);
      break;
    }
    for (nfds_t k = 0; k < n; ++k) {
      if (fds[k].revents == 0) continue;
      int& fd = *owners[k];
      if (&fd == &in.fd[1]) {
        const ssize_t w =
            ::write(fd, options.input.data() + written, options.input.size() - written);
        if (w > 0) written += static_cast<size_t>(w);
        if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == options.input.size()) {
          in.closeEnd(1);
        }
        continue;
      }
      char buffer[65536];
      const ssize_t r = ::read(fd, buffer, sizeof buffer);
      if (r > 0) {
        (&fd == &out.fd[0] ? result.out : result.err).append(buffer, static_cast<size_t>(r));
      } else if (r == 0 || (errno != EAGAIN && errno != EINTR)) {
        (&fd == &out.fd[0] ? out : err).closeEnd(0);
      }
    }
  }
  in.closeEnd(1);

  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) {
    result.status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.status = 128 + WTERMSIG(status);
  }
  return result;
}

RunResult runSph(const std::vector<std::string>& args, const std::string& input,
                 const std::string& dir) {
  RunOptions options;
  options.input = input;
  options.dir = dir;
  return runProgram(sphBinary(), args, options);
}

}  // namespace sphtest
