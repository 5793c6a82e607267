// A failure that is not the user's (a bug in a command, a std::bad_alloc) still ends as one
// ERROR line that names the command, from the interpreter's last handler.
#include <catch2/catch.hpp>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "app/registry.h"
#include "app/session.h"
#include "core/error.h"
#include "shell/interpreter.h"

TEST_CASE("an internal error in a command is one ERROR line naming the command", "[shell]") {
  // A registry of one stand-in command whose run throws as a bug would.
  sph::Registry registry;
  sph::Entry bug{sph::EntryKind::Command,
                 "print",
                 "throws a logic error",
                 "print WORD",
                 "Throws std::logic_error: a stand-in for a bug in a command.",
                 [](sph::Session&, const sph::Args&) { throw std::logic_error("a bug"); }};
  bug.restart = sph::RestartRole::Stateless;
  registry.add(bug);
  sph::Session session(registry);
  std::FILE* out = std::tmpfile();
  std::FILE* err = std::tmpfile();
  session.log().setStreams(out, err);
  std::istringstream in("print now\n");
  std::string error;
  try {
    session.interpreter().runStream(in, "in.test");
  } catch (const sph::LocatedError& e) {
    error = e.what();
  }
  std::fclose(out);
  std::fclose(err);
  CHECK(error == "ERROR: internal error in print: a bug (in.test:1)\n  print now");
}
