#pragma once
#include <cstdio>
#include <string>
#include <string_view>

namespace sph {

// Every output file sph writes (dumps, restart and data files, .pvd/.series, print and fix
// print files, the log) goes through one policy, decided by what the path names now:
//
// - nothing, or a regular file: written to a temporary file beside it (PATH.tmp.PID), flushed
//   to the disk, then renamed over it, so the path only ever holds a complete file;
// - a symbolic link (relative or absolute, also one whose target does not exist yet): the
//   link is followed and its target written as above; the link stays a link;
// - a character device, a FIFO or a socket: opened and written directly, never replaced; a
//   FIFO that no process is reading is an error, not a wait;
// - a file that is this process's own standard output or error (/dev/stdout redirected to a
//   file): appended to, so the redirection keeps all of it;
// - a folder or a block device: refused.
//
// Any failure (a full device, a pipe whose reader left: SIGPIPE is ignored, see
// ignoreBrokenPipes) throws RunError "cannot write 'PATH': REASON", PATH as given, and leaves
// a replaced file as it was. Missing parent folders are created.
void writeOutputFile(const std::string& path, std::string_view text);

// Appends `text` to `path` under the same policy (a regular or missing file is appended to in
// place). A failed write to a regular file truncates it back to its length before, so it holds
// only whole pieces. `sync` flushes a regular file to the disk before returning; frequent
// small appends (print, fix print) pass false.
void appendOutputFile(const std::string& path, std::string_view text, bool sync = true);

// Opens `path` for a stream that stays open (the log): a regular or missing file is truncated
// (or appended to) in place, since it is written line by line, and its folder must exist;
// devices, FIFOs and sockets as above. Returns a stdio stream; throws RunError as above.
std::FILE* openOutputStream(const std::string& path, bool append);

// Makes a write to a pipe or socket whose reader went away fail with EPIPE instead of killing
// the process with SIGPIPE; called once at start-up.
void ignoreBrokenPipes();

}  // namespace sph
