#pragma once
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace sph {

// How many OpenMP threads the steps of runs use. Results do not depend on the thread count
// (bit for bit), so the count may change between any two steps; two things lower it.
//
// Other processes. Each step waits for all its threads at every barrier; when another process
// holds a core, one thread is off the CPU for a scheduler slice at a time while the others
// spin waiting for it, and two 2-thread runs on 2 cores take several times as long as two
// 1-thread runs (share/bench/README.md). Every fifth of a second the budget measures how busy
// the CPUs this process may run on were, less its own use, and caps the count at the CPUs
// left (at least one, at most what was asked for).
//
// Short steps. Where a step takes under a few milliseconds, its dozen parallel loops' fork and
// join cost as much as a second thread gains (scenes of a few thousand particles), so the
// budget times a tenth of a second of steps on one thread against as long on the cap and keeps
// the faster, trying again every few seconds of steps.
//
// Small scenes. A step of fewer than kParticlesPerThread particles per thread spends more in
// the fork and join of its parallel loops than the threads gain (scenes of 1 200 to 1 400
// particles ran slower on two threads than on one, 2 000 and more faster), so the budget takes
// no more threads than that many particles each, without a timing trial.
//
// The OpenMP thread count is the process's, and so is the budget (threadBudget()): what it
// learnt carries over from one run to the next, which matters for scripts that run many short
// runs. Between runs the count is the one asked for.
class ThreadBudget {
 public:
  static constexpr std::int64_t kParticlesPerThread = 800;

  // Around each run: startRun takes the count asked for (omp_get_max_threads()) and sets the
  // budget's for a run of `particles` (this process's); endRun puts the asked-for count back.
  void startRun(std::int64_t particles);
  void endRun();
  // Called before each step of a run.
  void beforeStep();

  int requested() const { return requested_; }
  // The most threads the run's particle count allows (requested() where it allows as many).
  int sizeCap() const { return std::min(sizeCap_, requested_); }
  // Over the current run: steps under a cap set by other processes' use, the fewest threads
  // then, and steps on one thread below the cap because that was faster.
  std::int64_t loadReducedSteps() const { return loadReducedSteps_; }
  int fewest() const { return fewest_; }
  std::int64_t fasterReducedSteps() const { return fasterReducedSteps_; }

  // The cap when `others` CPUs' worth of work of other processes runs on the `cpus` CPUs this
  // process may use: `requested` below half a CPU of others, else the CPUs left, rounded,
  // from 1 to `requested`.
  static int choose(int requested, int cpus, double others);

 private:
  struct Sample {
    std::chrono::steady_clock::time_point wall;
    double busySeconds = 0.0;  // all work on our CPUs (from /proc/stat)
    double ownSeconds = 0.0;   // this process's CPU time
  };
  static std::optional<Sample> sample(const std::vector<int>& cpus);
  void use(int threads);
  void sampleLoad(std::chrono::steady_clock::time_point now);
  // At the end of a timing trial of `stepSeconds` per step on the current count.
  void tune(double stepSeconds);

  enum class Phase { OnCap, OnOne, Settled };
  bool initialised_ = false, enabled_ = false;
  // cap_: the smaller of loadCap_ (the CPUs other processes leave) and sizeCap_ (the particles).
  int requested_ = 1, cap_ = 1, loadCap_ = 1, sizeCap_ = 1, current_ = 1, fewest_ = 1;
  std::vector<int> cpus_;  // the CPUs of this process's affinity mask
  std::optional<Sample> last_;
  // The timing trial: the time inside steps (not between runs) and the steps.
  std::optional<std::chrono::steady_clock::time_point> stepStart_;
  double trialSeconds_ = 0.0;
  std::int64_t trialSteps_ = 0;
  Phase phase_ = Phase::OnCap;
  double capStepSeconds_ = 0.0;
  int settledTrials_ = 0;
  std::int64_t loadReducedSteps_ = 0, fasterReducedSteps_ = 0;
};

// The process's budget.
ThreadBudget& threadBudget();

}  // namespace sph
