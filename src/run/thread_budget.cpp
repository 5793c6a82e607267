#include "run/thread_budget.h"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace sph {

namespace {
// Long enough for /proc/stat's ticks (1/100 s) to resolve a fifth of a core, short enough that
// a script of short runs is on the right count after its first fifth of a second.
constexpr std::chrono::milliseconds kInterval{200};
// A timing trial of one thread count: long enough for a few dozen short steps.
constexpr std::chrono::milliseconds kTrial{100};
// Steps longer than this gain from every thread whatever the barriers cost: no timing trial
// (a trial runs a tenth of a second on one thread). Scenes of 2 000 particles and more, whose
// steps take a tenth of this or more, gained from a second thread (share/bench/README.md).
constexpr double kShortStepSeconds = 1e-3;
// Trials between trials of one thread against the cap (5 s).
constexpr int kSettledTrials = 50;

std::vector<int> affinityCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  }
  return cpus;
}

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

ThreadBudget& threadBudget() {
  static ThreadBudget budget;
  return budget;
}

void ThreadBudget::startRun(std::int64_t particles) {
  if (!initialised_) {
    initialised_ = true;
    const char* fixed = std::getenv("SPH_FIXED_THREADS");
    cpus_ = affinityCpus();
    last_ = sample(cpus_);
    enabled_ = !(fixed && std::string(fixed) == "1") && !cpus_.empty() && last_.has_value();
  }
  const int requested = omp_get_max_threads();
  if (requested != requested_) {
    requested_ = cap_ = loadCap_ = current_ = requested;
    phase_ = Phase::OnCap, trialSeconds_ = 0.0, trialSteps_ = 0;
  }
  sizeCap_ = enabled_ ? static_cast<int>(std::clamp<std::int64_t>(particles / kParticlesPerThread,
                                                                  1, requested_))
                      : requested_;
  if (const int cap = std::min(loadCap_, sizeCap_); cap != cap_) {
    cap_ = current_ = cap;
    phase_ = Phase::OnCap, trialSeconds_ = 0.0, trialSteps_ = 0;
  }
  loadReducedSteps_ = fasterReducedSteps_ = 0;
  stepStart_.reset();
  fewest_ = cap_;
  if (enabled_ && current_ != requested_) omp_set_num_threads(current_);
}

void ThreadBudget::endRun() {
  if (current_ != requested_) omp_set_num_threads(requested_);
}

void ThreadBudget::use(int threads) {
  if (threads != current_) omp_set_num_threads(threads);
  current_ = threads;
}

int ThreadBudget::choose(int requested, int cpus, double others) {
  // Under half a CPU of others (a shell, a short burst) the machine counts as quiet, and a
  // request beyond the CPUs is the user's own choice.
  if (others < 0.5) return std::max(requested, 1);
  const int left = static_cast<int>(std::lround(static_cast<double>(cpus) - others));
  return std::clamp(left, 1, std::max(requested, 1));
}

// The busy time of every CPU in `cpus` (user, nice, system, irq, softirq, steal: all but idle
// and iowait) from the "cpuN" lines of /proc/stat, and this process's own CPU time.
std::optional<ThreadBudget::Sample> ThreadBudget::sample(const std::vector<int>& cpus) {
  std::ifstream in("/proc/stat");
  if (!in) return std::nullopt;
  static const double tick = static_cast<double>(sysconf(_SC_CLK_TCK));
  Sample s;
  s.wall = std::chrono::steady_clock::now();
  s.ownSeconds = processCpuSeconds();
  std::string line;
  size_t found = 0;
  while (std::getline(in, line)) {
    if (line.compare(0, 3, "cpu") != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') {
      continue;
    }
    std::istringstream words(line.substr(3));
    int cpu = -1;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    words >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
    if (std::find(cpus.begin(), cpus.end(), cpu) == cpus.end()) continue;
    s.busySeconds += (user + nice + system + irq + softirq + steal) / tick;
    ++found;
  }
  if (found != cpus.size()) return std::nullopt;
  return s;
}

void ThreadBudget::tune(double stepSeconds) {
  switch (phase_) {
    case Phase::OnCap:
      capStepSeconds_ = stepSeconds;
      if (cap_ > 1 && stepSeconds < kShortStepSeconds) {
        phase_ = Phase::OnOne;
        use(1);
      } else {
        phase_ = Phase::Settled, settledTrials_ = 0;
      }
      break;
    case Phase::OnOne:
      use(stepSeconds < capStepSeconds_ ? 1 : cap_);
      phase_ = Phase::Settled, settledTrials_ = 0;
      break;
    case Phase::Settled:
      if (++settledTrials_ >= kSettledTrials) phase_ = Phase::OnCap, use(cap_);
      break;
  }
}

void ThreadBudget::sampleLoad(std::chrono::steady_clock::time_point now) {
  if (now - last_->wall < kInterval) return;
  const auto s = sample(cpus_);
  if (!s) return;
  const double wall = std::chrono::duration<double>(s->wall - last_->wall).count();
  const double others =
      std::max(0.0, (s->busySeconds - last_->busySeconds) - (s->ownSeconds - last_->ownSeconds)) /
      wall;
  last_ = s;
  loadCap_ = choose(requested_, static_cast<int>(cpus_.size()), others);
  const int cap = std::min(loadCap_, sizeCap_);
  if (cap == cap_) return;
  // Another process came or went: time the new cap afresh.
  cap_ = cap, phase_ = Phase::OnCap;
  use(cap_);
  trialSeconds_ = 0.0, trialSteps_ = 0;
}

void ThreadBudget::beforeStep() {
  if (!enabled_ || requested_ <= 1) return;
  const auto now = std::chrono::steady_clock::now();
  if (stepStart_)
    trialSeconds_ += std::chrono::duration<double>(now - *stepStart_).count(), ++trialSteps_;
  sampleLoad(now);
  if (trialSeconds_ >= std::chrono::duration<double>(kTrial).count() && trialSteps_ > 0) {
    tune(trialSeconds_ / static_cast<double>(trialSteps_));
    trialSeconds_ = 0.0, trialSteps_ = 0;
  }
  stepStart_ = std::chrono::steady_clock::now();
  fewest_ = std::min(fewest_, cap_);
  if (loadCap_ < std::min(requested_, sizeCap_)) ++loadReducedSteps_;
  if (phase_ == Phase::Settled && current_ < cap_) ++fasterReducedSteps_;
}

}  // namespace sph
