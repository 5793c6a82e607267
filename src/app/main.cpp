// sph: the command-line entry point. Parses the flags, sets up the session, then reads a
// script (-in FILE or stdin) or runs the interactive shell on a terminal.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "app/command_line.h"
#include "app/command_reference.h"
#include "app/registry.h"
#include "app/session.h"
#include "core/version.h"
#include "core/communicator.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/output_file.h"
#include "core/path_policy.h"
#include "shell/interactive.h"
#include "shell/interpreter.h"

namespace {
int runSph(int argc, char** argv);
}

int main(int argc, char** argv) {
  sph::ignoreBrokenPipes();
  sph::initParallel(argc, argv);
  int status = 1;
  try {
    status = runSph(argc, argv);
  } catch (const std::exception& e) {
    // Not an input or run error, which every rank meets together: a bug, or memory running
    // out on this rank alone. The other ranks may be waiting for this one, so all stop.
    std::fprintf(stderr, "ERROR: internal error on MPI rank %d: %s\n", sph::world().rank(),
                 e.what());
    sph::abortParallel(70);
  }
  sph::finalizeParallel();
  return status;
}

namespace {
int runSph(int argc, char** argv) {
  using namespace sph;
  CommandLine options;
  try {
    options = parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::invalid_argument& e) {
    if (world().root()) std::fprintf(stderr, "ERROR: command line: %s\n", e.what());
    return 1;
  }
  const Registry& registry = commandRegistry();
  // (On several MPI ranks rank 0 speaks for all.)
  if (options.help) {
    const std::string text =
        options.helpMarkdown ? commandReferenceMarkdown(registry) : usageText(registry);
    if (world().root()) std::fputs(text.c_str(), stdout);
    return 0;
  }
  if (options.version) {
    if (world().root()) std::printf("sph %s%s\n", kVersion, builtWithMpi() ? " (MPI)" : "");
    return 0;
  }

  Session session(registry);
  session.safeMode = options.safe;
  session.log().setScreen(options.screen);
  if (options.echo) session.interpreter().setEcho(*options.echo);
  try {
    if (options.logFile) session.log().openLogFile(*options.logFile, false);
    for (const auto& [name, values] : options.vars) {
      Variable v;
      v.style = VariableStyle::Index;
      v.values = values;
      session.variables().define(name, v);
    }
  } catch (const InputError& e) {
    session.log().error(std::string("ERROR: ") + e.what());
    return 1;
  }
  // The command line's own files (-in, -log) are the invoker's choice; the script's are not.
  setFilesConfined(options.safe);

  // Rank 0 reads the input for all (mpirun gives it the standard input).
  const Communicator& comm = world();
  const bool terminal = comm.broadcast(isatty(STDIN_FILENO) != 0 ? "1" : "0") == "1";
  if (comm.parallel() && (options.interactive || (!options.inputFile && terminal))) {
    session.log().error(
        "ERROR: the interactive shell runs on one rank; on several MPI ranks give a script "
        "with -in FILE or on standard input");
    return 1;
  }
  if (options.inputFile || !terminal) installScriptInterruptHandlers();
  int status = 0;
  try {
    if (options.inputFile) {
      session.interpreter().runFile(*options.inputFile);
      if (options.interactive) status = runInteractiveShell(session);
    } else if (terminal) {
      std::printf(
          "sph %s: smoothed-particle hydrodynamics. Type help for the commands, "
          "Ctrl-D to leave.\n",
          kVersion);
      status = runInteractiveShell(session);
    } else {
      session.interpreter().runStream(std::cin, "stdin");
    }
  } catch (const LocatedError& e) {
    session.log().error(e.what());
    status = interruptSignal != 0 ? 128 + interruptSignal : 1;
  } catch (const QuitRequest& quit) {
    status = quit.status;
  }
  try {
    session.log().checkWrites();  // the last lines, still buffered
  } catch (const RunError& e) {
    session.log().error(std::string("ERROR: ") + e.what());
    if (status == 0) status = 1;
  }
  return status;
}
}  // namespace
