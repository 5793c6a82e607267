#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

// The ranks of an MPI run, as the engine sees them: who this rank is, global reductions, and
// the few exchange patterns the domain decomposition uses. A build without MPI (SPH_MPI off),
// and an MPI build started without mpirun or before MPI_Init (the unit tests), see one rank,
// and every operation is the identity. Every call is collective: all ranks make it, in the
// same order.
class Communicator {
 public:
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  double sum(double value) const;
  double min(double value) const;
  double max(double value) const;
  std::int64_t sum(std::int64_t value) const;
  std::int64_t max(std::int64_t value) const;
  // Element-wise sum (in place).
  void sum(std::vector<double>& values) const;
  // True on every rank when it is true on any.
  bool any(bool value) const;
  // The lowest rank for which value is true, or -1.
  int firstWith(bool value) const;
  // Rank `from`'s text, on every rank.
  std::string broadcast(const std::string& text, int from = 0) const;
  // Sends `send` to rank `to` while receiving from rank `from` (-1: none, and then nothing
  // is sent or received). Either may be this rank.
  std::vector<char> sendReceive(const std::vector<char>& send, int to, int from) const;
  // send[r] goes to rank r; returns what each rank sent this one, in rank order.
  std::vector<std::vector<char>> allToAll(const std::vector<std::vector<char>>& send) const;
  // Every rank's bytes, concatenated in rank order, on rank 0 (empty elsewhere).
  std::vector<char> gather(const std::vector<char>& local) const;

  // Reductions and broadcasts made so far on several ranks (each a latency-bound message
  // round, whose cost grows with log(ranks)): for the run summary.
  std::int64_t collectives() const { return collectives_; }

 private:
  mutable std::int64_t collectives_ = 0;
  friend Communicator& world();
  friend void initParallel(int& argc, char**& argv);
  int rank_ = 0, size_ = 1;
};

// The communicator of all ranks (one rank until initParallel).
Communicator& world();
// MPI_Init (with threads funnelled through the main thread) when sph is built with MPI and
// was started by an MPI launcher (mpirun, srun); a no-op otherwise.
void initParallel(int& argc, char**& argv);
// MPI_Finalize, after the last collective call (a no-op without MPI).
void finalizeParallel();
// Ends every rank at once with `status` (MPI_Abort): for a failure that only this rank saw
// and the others would wait for forever. Without MPI, std::exit.
[[noreturn]] void abortParallel(int status);
// Whether this build has MPI.
bool builtWithMpi();

}  // namespace sph
