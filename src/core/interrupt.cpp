#include "core/interrupt.h"

#include <csignal>

#include "core/error.h"

namespace sph {

namespace {
extern "C" void requestInterrupt(int signal) {
  // Only async-signal-safe work: two lock-free atomics, and the default action back for the
  // next signal of either kind.
  interruptSignal = signal;
  interruptRequested = true;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
}  // namespace

void installScriptInterruptHandlers() {
  std::signal(SIGINT, requestInterrupt);
  std::signal(SIGTERM, requestInterrupt);
}

std::string interruptName() {
  return interruptSignal == SIGTERM ? "SIGTERM" : "Ctrl-C";
}

void stopIfInterrupted() {
  if (interruptRequested.exchange(false)) throw RunError("interrupted (" + interruptName() + ")");
}

}  // namespace sph
