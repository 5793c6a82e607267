#pragma once
#include <string>

#include "core/communicator.h"
#include "core/error.h"

namespace sph {

// Runs `body` on every rank and makes its failure everyone's: where it throws RunError or
// InputError on some ranks (a non-finite value in one subdomain, a file only rank 0 writes),
// every rank throws the error of the lowest such rank, so that all leave the step together
// and none waits for the others in a later exchange. `body` itself must not communicate
// after it may have thrown. One rank: just body().
template <typename F>
void agreeOnFailure(const Communicator& comm, F&& body) {
  if (!comm.parallel()) {
    body();
    return;
  }
  std::string failure;  // "R" or "I<word> " then the message
  try {
    body();
  } catch (const RunError& e) {
    failure = std::string("R") + e.what();
  } catch (const InputError& e) {
    failure = "I" + std::to_string(e.word()) + " " + e.what();
  }
  const int first = comm.firstWith(!failure.empty());
  if (first < 0) return;
  failure = comm.broadcast(failure, first);
  if (failure[0] == 'R') throw RunError(failure.substr(1));
  const size_t space = failure.find(' ');
  throw InputError(failure.substr(space + 1), std::stoi(failure.substr(1, space - 1)));
}

}  // namespace sph
