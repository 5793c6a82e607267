// The Communicator of a build without MPI: one rank, every operation the identity.
#include <cstdlib>

#include "core/communicator.h"

namespace sph {

Communicator& world() {
  static Communicator comm;
  return comm;
}

void initParallel(int&, char**&) {}
void finalizeParallel() {}
void abortParallel(int status) {
  std::exit(status);
}
bool builtWithMpi() {
  return false;
}

double Communicator::sum(double v) const {
  return v;
}
double Communicator::min(double v) const {
  return v;
}
double Communicator::max(double v) const {
  return v;
}
std::int64_t Communicator::sum(std::int64_t v) const {
  return v;
}
std::int64_t Communicator::max(std::int64_t v) const {
  return v;
}
void Communicator::sum(std::vector<double>&) const {}
bool Communicator::any(bool value) const {
  return value;
}
int Communicator::firstWith(bool value) const {
  return value ? 0 : -1;
}
std::string Communicator::broadcast(const std::string& text, int) const {
  return text;
}
std::vector<char> Communicator::sendReceive(const std::vector<char>& send, int to, int from) const {
  return to == 0 && from == 0 ? send : std::vector<char>();
}
std::vector<std::vector<char>> Communicator::allToAll(
    const std::vector<std::vector<char>>& send) const {
  return send;
}
std::vector<char> Communicator::gather(const std::vector<char>& local) const {
  return local;
}

}  // namespace sph
