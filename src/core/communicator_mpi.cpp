// The Communicator over MPI_COMM_WORLD (built when SPH_MPI is on).
#include <mpi.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "core/communicator.h"

namespace sph {

namespace {
template <typename T>
T reduce(T value, MPI_Datatype type, MPI_Op op, const Communicator& comm, std::int64_t& count) {
  if (!comm.parallel()) return value;
  ++count;
  T result{};
  MPI_Allreduce(&value, &result, 1, type, op, MPI_COMM_WORLD);
  return result;
}

int toInt(size_t n) {
  if (n > static_cast<size_t>(std::numeric_limits<int>::max())) {
    throw std::length_error("MPI message of more than 2^31 bytes");
  }
  return static_cast<int>(n);
}
}  // namespace

Communicator& world() {
  static Communicator comm;
  return comm;
}

void initParallel(int& argc, char**& argv) {
  // Started by mpirun (OpenMPI, MPICH's Hydra, or any PMIx launcher such as srun): MPI. Run
  // by hand, sph is one rank without MPI at all, since a singleton MPI_Init takes about
  // 0.4 s, which every start of the shell and every script would pay.
  const bool launched =
      std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (!launched) return;
  int provided = 0;
  // OpenMP threads run inside each rank; only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  Communicator& comm = world();
  MPI_Comm_rank(MPI_COMM_WORLD, &comm.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &comm.size_);
}

void finalizeParallel() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Finalize();
}

void abortParallel(int status) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized && world().parallel()) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

bool builtWithMpi() {
  return true;
}

double Communicator::sum(double v) const {
  return reduce(v, MPI_DOUBLE, MPI_SUM, *this, collectives_);
}
double Communicator::min(double v) const {
  return reduce(v, MPI_DOUBLE, MPI_MIN, *this, collectives_);
}
double Communicator::max(double v) const {
  return reduce(v, MPI_DOUBLE, MPI_MAX, *this, collectives_);
}
std::int64_t Communicator::sum(std::int64_t v) const {
  return reduce(v, MPI_INT64_T, MPI_SUM, *this, collectives_);
}
std::int64_t Communicator::max(std::int64_t v) const {
  return reduce(v, MPI_INT64_T, MPI_MAX, *this, collectives_);
}

void Communicator::sum(std::vector<double>& values) const {
  if (!parallel() || values.empty()) return;
  ++collectives_;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), toInt(values.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
}

bool Communicator::any(bool value) const {
  return reduce(value ? 1 : 0, MPI_INT, MPI_MAX, *this, collectives_) != 0;
}

int Communicator::firstWith(bool value) const {
  const int mine = value ? rank_ : size_;
  const int first = reduce(mine, MPI_INT, MPI_MIN, *this, collectives_);
  return first == size_ ? -1 : first;
}

std::string Communicator::broadcast(const std::string& text, int from) const {
  if (!parallel()) return text;
  ++collectives_;
  std::uint64_t n = text.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, from, MPI_COMM_WORLD);
  std::string out = rank_ == from ? text : std::string(n, '\0');
  if (n > 0) MPI_Bcast(out.data(), toInt(n), MPI_CHAR, from, MPI_COMM_WORLD);
  return out;
}

std::vector<char> Communicator::sendReceive(const std::vector<char>& send, int to, int from) const {
  if (to == rank_ && from == rank_) return send;
  const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
  std::uint64_t sendCount = send.size(), recvCount = 0;
  MPI_Sendrecv(&sendCount, 1, MPI_UINT64_T, dest, 1, &recvCount, 1, MPI_UINT64_T, source, 1,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::vector<char> received(source == MPI_PROC_NULL ? 0 : recvCount);
  MPI_Sendrecv(send.data(), toInt(send.size()), MPI_CHAR, dest, 2, received.data(),
               toInt(received.size()), MPI_CHAR, source, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return received;
}

std::vector<std::vector<char>> Communicator::allToAll(
    const std::vector<std::vector<char>>& send) const {
  if (!parallel()) return send;
  const size_t n = static_cast<size_t>(size_);
  std::vector<int> sendCounts(n), recvCounts(n), sendOffsets(n), recvOffsets(n);
  for (size_t r = 0; r < n; ++r) sendCounts[r] = toInt(send[r].size());
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  size_t sendTotal = 0, recvTotal = 0;
  for (size_t r = 0; r < n; ++r) {
    sendOffsets[r] = toInt(sendTotal), recvOffsets[r] = toInt(recvTotal);
    sendTotal += static_cast<size_t>(sendCounts[r]),
        recvTotal += static_cast<size_t>(recvCounts[r]);
  }
  std::vector<char> sendBuffer, recvBuffer(recvTotal);
  sendBuffer.reserve(sendTotal);
  for (const auto& part : send) sendBuffer.insert(sendBuffer.end(), part.begin(), part.end());
  MPI_Alltoallv(sendBuffer.data(), sendCounts.data(), sendOffsets.data(), MPI_CHAR,
                recvBuffer.data(), recvCounts.data(), recvOffsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::vector<char>> received(n);
  for (size_t r = 0; r < n; ++r) {
    const auto first = recvBuffer.begin() + recvOffsets[r];
    received[r].assign(first, first + recvCounts[r]);
  }
  return received;
}

std::vector<char> Communicator::gather(const std::vector<char>& local) const {
  if (!parallel()) return local;
  const int count = toInt(local.size());
  std::vector<int> counts(root() ? static_cast<size_t>(size_) : 0), offsets(counts.size());
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  size_t total = 0;
  for (size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = toInt(total);
    total += static_cast<size_t>(counts[r]);
  }
  std::vector<char> all(total);
  MPI_Gatherv(local.data(), count, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  return all;
}

}  // namespace sph
