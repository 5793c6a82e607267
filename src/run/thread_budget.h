#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace sph {

// How many OpenMP threads the next steps of a run use, on a machine that other processes may
// share. Each step waits for all its threads at every barrier; when another process holds a
// core, one of the threads is off the CPU for a scheduler slice at a time and the others spin
// waiting for it, so two 2-thread runs on 2 cores each take several times as long as a
// 1-thread run (measured in share/bench/README.md). Between steps the budget measures how
// busy the CPUs this process may run on were, less its own use, and runs on as many threads
// as there are CPUs left (at least one, at most what was asked for). Results do not depend
// on the thread count (bit for bit), so the count may change between any two steps.
class ThreadBudget {
 public:
  // `requested`: the threads asked for (omp_get_max_threads() when the run starts).
  explicit ThreadBudget(int requested);
  // Puts the requested count back (the next command sees the user's setting).
  ~ThreadBudget();
  ThreadBudget(const ThreadBudget&) = delete;
  ThreadBudget& operator=(const ThreadBudget&) = delete;

  // Called before each step: about every half second, measures and sets the thread count.
  void beforeStep();
  int requested() const { return requested_; }
  // Steps run with fewer threads than requested, and the fewest used.
  std::int64_t reducedSteps() const { return reducedSteps_; }
  int fewest() const { return fewest_; }

  // The threads to use when `others` CPUs' worth of work of other processes runs on the
  // `cpus` CPUs this process may use: `requested` below half a CPU of others, else the CPUs
  // left, rounded, from 1 to `requested`.
  static int choose(int requested, int cpus, double others);

 private:
  struct Sample {
    std::chrono::steady_clock::time_point wall;
    double busySeconds = 0.0;  // all work on our CPUs (from /proc/stat)
    double ownSeconds = 0.0;   // this process's CPU time
  };
  static std::optional<Sample> sample(const std::vector<int>& cpus);

  int requested_;
  int current_;
  int fewest_;
  std::vector<int> cpus_;  // the CPUs of this process's affinity mask
  std::optional<Sample> last_;
  std::int64_t reducedSteps_ = 0;
  bool enabled_;
};

}  // namespace sph
