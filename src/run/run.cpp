#include "run/run.h"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>

#include "core/communicator.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/run_agreement.h"
#include "output/thermo.h"
#include "output/vtu_writer.h"
#include "parallel/balance.h"
#include "parallel/domain_exchange.h"
#include "run/neighbor_manager.h"
#include "run/one_mass.h"
#include "run/pair_style_fixes.h"
#include "run/run_checks.h"
#include "run/step_rollback.h"
#include "run/thread_budget.h"
#include "sph/force_loop.h"
#include "state/run_context.h"

namespace sph {

namespace {
using Clock = std::chrono::steady_clock;

// What the summary line of a whole `run` reports, over all its chunks (run N every M).
struct RunTotals {
  Clock::time_point start = Clock::now();
  std::int64_t startStep = 0;
  double startTime = 0.0;
  std::int64_t builds = 0;                           // neighbour-list builds of the finished chunks
  std::int64_t collectives = world().collectives();  // at the start
  // ThreadBudget: steps under a cap set by other processes' use, the fewest threads then,
  // and steps on one thread because it was faster.
  std::int64_t reducedThreadSteps = 0, fasterThreadSteps = 0;
  int fewestThreads = 0;
};

// What the ranks exchanged over a whole run, per step and rank (means over the ranks), and
// the share of the loop time it took (waiting for the other ranks included).
std::string exchangeSummary(const Particles& particles, double steps, double seconds,
                            std::int64_t collectivesAtStart) {
  const Communicator& comm = world();
  const double collectives = static_cast<double>(comm.collectives() - collectivesAtStart);
  const ExchangeCounters& c = exchangeCounters();
  const double perStep = 1.0 / (std::max(steps, 1.0) * comm.size());
  // Reduced one after the other (the same order on every rank).
  std::vector<double> sums{c.refresh.bytes,
                           c.refresh.messages,
                           c.build.bytes,
                           c.build.messages,
                           c.migrate.bytes,
                           c.migrate.messages,
                           c.refresh.seconds + c.build.seconds + c.migrate.seconds};
  comm.sum(sums);
  const double share = seconds > 0 ? 100.0 * sums[6] / comm.size() / seconds : 0.0;
  const double spread = imbalance(particles, comm);
  const auto kind = [&](size_t k, const char* name) {
    return fmt::format("{} {:.4g} kB in {:.3g} messages", name, sums[k] * perStep / 1e3,
                       sums[k + 1] * perStep);
  };
  return fmt::format(
      "MPI exchange per step and rank: {}; {}; {}; {:.3g}% of the loop time (mean over {} "
      "ranks); {:.3g} reductions and broadcasts per step; particle imbalance {:.4g} (max over "
      "mean)",
      kind(0, "ghost refresh"), kind(2, "halo builds"), kind(4, "migration"), share, comm.size(),
      collectives / std::max(steps, 1.0), spread);
}

// One uninterrupted stretch of steps: set-up, the Verlet loop, output.
class Runner {
 public:
  explicit Runner(const RunEnvironment& env) : env_(env), system_(env.system) {}

  void run(std::int64_t steps, bool firstChunk, bool lastChunk, RunTotals& totals);

 private:
  void setup();
  // `virial`: also the pair forces' virial, for thermo press.
  void computeForces(RunContext& context, bool virial);
  // The pair loop over the run's neighbour structure, into P (the particles or a copy).
  void pairForces(Particles& P, bool virial);
  // `output`: the step prints thermo.
  void step(RunContext& context, bool output);
  // Whether the step prints thermo (`last`: the run's last step).
  bool thermoDue(std::int64_t step, bool last) const;
  // `force`: thermo whatever the step; `runStart`: the set-up output of a run (dump_modify
  // first).
  void output(bool force, bool runStart);
  void writeDumps(bool runStart);
  void writeRestartIfDue();
  void showProgress(std::int64_t done, std::int64_t total);

  const RunEnvironment& env_;
  System& system_;
  NeighborManager neighbors_;
  PhysicsConfig config_;
  // What the pair style computes besides forces (pair_style_fixes.h), then the script's fixes.
  std::vector<std::unique_ptr<Fix>> pairStyleFixes_;
  std::vector<Fix*> fixes_;
  PairArrays pairArrays_;
  StepRollback rollback_;
  double deltaP_ = 0.0;
  bool continuation_ = false;  // the run continues the last one exactly
  RunStats stats_;
  Clock::time_point start_, lastProgress_;
  std::int64_t lastThermoStep_ = -1;
  bool virialForThermo_ = false;  // thermo asks for press
};

void Runner::setup() {
  pairStyleFixes_.clear(), fixes_.clear();
  if (system_.pair) pairStyleFixes_ = pairStyleFixes(*system_.pair);
  for (const auto& fix : pairStyleFixes_) fixes_.push_back(fix.get());
  for (const auto& fix : system_.fixes) fixes_.push_back(fix.get());
  for (Fix* fix : fixes_) fix->contribute(config_);
  if (system_.pair) {
    config_.evolveEnergy = pairLoopWritesEnergy(*system_.pair, config_, system_.dimension);
  }
  config_.oneMass = oneMassEverywhere(system_.particles, world());
  agreeOnFailure(world(), [&] { checkReadyToRun(system_, config_); });
  const double support = 2.0 * system_.pair->h;
  deltaP_ = resolveDeltaP(system_);
  neighbors_.configure(support, listCutoff(system_) - support, config_.neighborList,
                       config_.neighborList || config_.neighborsBeforeForces);
  neighbors_.setBalance(config_.balance);
  continuation_ = neighbors_.start(system_);
  virialForThermo_ = thermoUsesPress(system_.thermo, env_.variables);
}

bool Runner::thermoDue(std::int64_t step, bool last) const {
  const int every = system_.thermo.every;
  return last || (every > 0 && step % every == 0);
}

// Density updates, equations of state, the pair loop and the post-force fixes.
void Runner::computeForces(RunContext& context, bool virial) {
  Particles& P = system_.particles;
  const Communicator& comm = world();
  for (Fix* fix : fixes_) agreeOnFailure(comm, [&] { fix->updateDensity(context); });
  for (Fix* fix : fixes_) agreeOnFailure(comm, [&] { fix->preForce(context); });
  refreshGhosts(P);
  for (Fix* fix : fixes_) agreeOnFailure(comm, [&] { fix->boundaryStates(context); });
  pairForces(P, virial);
  for (Fix* fix : fixes_) agreeOnFailure(comm, [&] { fix->postForce(context); });
}

void Runner::pairForces(Particles& P, bool virial) {
  double share = 0.0;
  double* const w = virial ? &share : nullptr;
  computePairForces(P, neighbors_.ranges(), *system_.pair, config_, system_.dimension, deltaP_,
                    pairArrays_, PairLoopPath::Compiled, w);
  if (virial) system_.pairVirial = {system_.step, world().sum(share)};
}

// On several MPI ranks each check and fix hook that may fail in one subdomain is agreed on
// (agreeOnFailure), so that every rank leaves a failing step at the same point.
void Runner::step(RunContext& context, bool output) {
  const Communicator& comm = world();
  rollback_.save(system_.particles, config_.evolveEnergy);
  for (Fix* fix : fixes_) {
    agreeOnFailure(comm, [&] { fix->initialIntegrate(context); });
  }
  for (Fix* fix : fixes_) fix->postIntegrate(context);
  const double timeBefore = system_.time;
  system_.time += system_.dt;
  ++system_.step;
  // The run command refuses a clock that cannot advance; a time step changed during the run
  // (fix dt/sph) is checked here.
  if (!(system_.time > timeBefore) || !std::isfinite(system_.time)) {
    throw RunError(
        fmt::format("step {}: the time t = {:.6g} s does not advance to a finite "
                    "value with dt = {:.6g} s",
                    system_.step, timeBefore, system_.dt));
  }
  // Positions change only in initialIntegrate and postIntegrate: check them before they are
  // binned.
  MoveCheck moved;
  agreeOnFailure(comm, [&] {
    moved = checkMovedParticles(system_, config_.evolveEnergy,
                                [this] { rollback_.saveWhole(system_.particles); });
  });
  // A rebuild on several ranks hands particles between them, which the reordering of the
  // saved state cannot follow: the whole store is saved instead.
  const auto beforeRebuild = [&] {
    if (comm.parallel()) rollback_.saveWhole(system_.particles);
  };
  if (neighbors_.update(system_, comm.any(moved.removed), moved.largestMove2, beforeRebuild)) {
    rollback_.permute(neighbors_.lastPermutation());
  }
  computeForces(context, output && virialForThermo_);
  for (Fix* fix : fixes_) {
    agreeOnFailure(comm, [&] { fix->finalIntegrate(context); });
  }
  agreeOnFailure(comm, [&] {
    checkFinite(system_, config_.evolveEnergy);
    // The screen's pipe closed or the log's disk is full (seen on rank 0 only): the step
    // stops here, agreed with the finite check at no extra exchange.
    if (context.log.writeFailed()) context.log.checkWrites();
  });
  for (Fix* fix : fixes_) agreeOnFailure(comm, [&] { fix->endOfStep(context); });
}

void Runner::writeDumps(bool runStart) {
  for (const auto& dump : system_.dumps) {
    const bool first = runStart && dump->first() && !dump->firstWritten;
    if ((system_.step % dump->every() != 0 && !first) || dump->lastWrittenStep == system_.step) {
      continue;
    }
    agreeOnFailure(world(), [&] { dump->write(system_); });
    dump->lastWrittenStep = system_.step;
    dump->firstWritten = dump->firstWritten || first;
  }
}

// restart N FILE: after the step's output, so that a run read back from the file neither
// repeats nor misses any of it.
void Runner::writeRestartIfDue() {
  RestartSettings& r = system_.restart;
  if (r.every <= 0 || system_.step % r.every != 0) return;
  neighbors_.finish(system_, true);  // the file's run continues from here
  const bool alternate = r.files.size() == 2;
  const std::string path = alternate ? r.files[r.next] : vtuStepFile(r.files[0], system_.step);
  if (alternate) r.next = 1 - r.next;  // what the file records: the other one is next
  try {
    env_.writeRestart(path);
  } catch (const RunError& e) {
    if (alternate) r.next = 1 - r.next;
    throw RunError(fmt::format("restart: at step {}: {}", system_.step, e.what()));
  }
}

void Runner::output(bool force, bool runStart) {
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  stats_.cpuSeconds = seconds;
  stats_.neighborPairs = world().sum(neighbors_.candidatePairs());
  if (thermoDue(system_.step, force) && lastThermoStep_ != system_.step) {
    env_.log.message(thermoLine(system_, system_.thermo, stats_, env_.expressions));
    lastThermoStep_ = system_.step;
  }
  writeDumps(runStart);
}

void Runner::showProgress(std::int64_t done, std::int64_t total) {
  Log& log = env_.log;
  if (!log.progressShown()) return;
  const auto now = Clock::now();
  if (now - lastProgress_ < std::chrono::milliseconds(250) && done < total) return;
  lastProgress_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
  log.progress(fmt::format("  step {} ({}/{}, {:.0f}%)  {:.1f} steps/s  ETA {:.1f} s", system_.step,
                           done, total, 100.0 * done / std::max<std::int64_t>(total, 1), rate,
                           eta));
}

void Runner::run(std::int64_t steps, bool firstChunk, bool lastChunk, RunTotals& totals) {
  start_ = lastProgress_ = Clock::now();
  if (firstChunk) exchangeCounters() = ExchangeCounters();
  // The set-up (neighbours, first forces) already on the budget's threads; the asked-for
  // count again after the run, also when it fails.
  ThreadBudget& threads = threadBudget();
  threads.startRun(static_cast<std::int64_t>(system_.particles.owned()));
  struct EndRun {
    ThreadBudget& budget;
    ~EndRun() { budget.endRun(); }
  } endRun{threads};
  setup();
  RunContext context{system_, env_.log, neighbors_.list(), config_, deltaP_, &neighbors_.ranges()};
  // The KDK step's forces come from the predicted state (fix nve/sph): recomputed from the
  // corrected state at the end of the last step they would differ, so a run that continues
  // the last one keeps that run's forces, and `run N` twice gives the bits of `run 2N`.
  if (!continuation_) {
    computeForces(context, virialForThermo_);
  } else if (virialForThermo_ && system_.pairVirial.step != system_.step &&
             thermoDue(system_.step, firstChunk)) {
    // The last run's forces are kept, but it printed no press at its end: the virial of the
    // pair forces of this state (as LAMMPS's set-up recomputes them), on a copy so that the
    // kept forces stay.
    Particles copy = system_.particles;
    pairForces(copy, true);
  }
  for (Fix* fix : fixes_) fix->setup(context);
  Log& log = env_.log;
  ExpressionHost& host = env_.expressions;
  if (firstChunk) {
    const Communicator& comm = world();
    const Decomposition& D = system_.decomposition;
    log.message(fmt::format(
        "Setting up run: {} particles ({} ghosts), {} candidate neighbour pairs, cutoff {:.6g} m "
        "(skin {:.6g} m), {}{} OpenMP threads{}{}",
        comm.sum(static_cast<std::int64_t>(system_.particles.owned())),
        comm.sum(static_cast<std::int64_t>(system_.particles.ghosts())),
        static_cast<std::uint64_t>(comm.sum(neighbors_.candidatePairs())),
        neighbors_.ranges().cutoff(), neighbors_.skin(),
        comm.parallel() ? fmt::format("{} MPI ranks ({} x {} x {}) of ", comm.size(), D.grid()[0],
                                      D.grid()[1], D.grid()[2])
                        : "",
        threads.requested(),
        threads.sizeCap() < threads.requested()
            ? fmt::format(" (at most {} for these particles: {} each at least)", threads.sizeCap(),
                          ThreadBudget::kParticlesPerThread)
            : "",
        !continuation_                   ? ""
        : neighbors_.neighborsReplayed() ? "; continues the last run (its neighbours and forces)"
                                         : "; continues the last run (its forces; neighbours "
                                           "built anew)"));
    log.message("Pair loop: " + describePairLoop(*system_.pair, config_, system_.dimension));
    log.message(thermoHeader(system_, system_.thermo, stats_, host));
  }
  output(firstChunk, firstChunk);

  for (std::int64_t k = 0; k < steps; ++k) {
    threads.beforeStep();
    if (interruptRequested.exchange(false)) {
      log.clearProgress();
      neighbors_.finish(system_, true);  // between steps: the state is consistent
      throw RunError(
          fmt::format("run: interrupted ({}) after {} of {} steps; the state is "
                      "that of step {}",
                      interruptName(), k, steps, system_.step));
    }
    const std::int64_t stepBefore = system_.step;
    const double timeBefore = system_.time, dtBefore = system_.dt;
    try {
      step(context, thermoDue(system_.step + 1, lastChunk && k + 1 == steps));
    } catch (const RunError&) {
      log.clearProgress();
      rollback_.restore(system_.particles);
      system_.step = stepBefore, system_.time = timeBefore, system_.dt = dtBefore;
      neighbors_.finish(system_, false);
      throw;
    }
    stats_.stepsPerSecond =
        static_cast<double>(k + 1) /
        std::max(1e-12, std::chrono::duration<double>(Clock::now() - start_).count());
    output(lastChunk && k + 1 == steps, false);
    writeRestartIfDue();
    showProgress(k + 1, steps);
  }
  log.clearProgress();
  neighbors_.finish(system_, true);
  system_.lastRunMemory = {{{"rollback copy", rollback_.memoryBytes()},
                            {"neighbour structures", neighbors_.memoryBytes()},
                            {"pair arrays", pairArrays_.memoryBytes()}},
                           system_.particles.owned()};
  totals.builds += neighbors_.builds();
  totals.fasterThreadSteps += threads.fasterReducedSteps();
  if (threads.loadReducedSteps() > 0) {
    totals.reducedThreadSteps += threads.loadReducedSteps();
    totals.fewestThreads = totals.fewestThreads == 0
                               ? threads.fewest()
                               : std::min(totals.fewestThreads, threads.fewest());
  }
  if (!lastChunk) return;
  const std::string footer = thermoFooter(system_.thermo);
  if (!footer.empty()) log.message(footer);
  const double seconds = std::chrono::duration<double>(Clock::now() - totals.start).count();
  const double done = static_cast<double>(system_.step - totals.startStep);
  const std::int64_t total = world().sum(static_cast<std::int64_t>(system_.particles.owned()));
  const double particles = static_cast<double>(total);
  log.message(fmt::format(
      "Loop time of {:.4g} s for {} steps with {} particles: {:.4g} steps/s, {:.4g} "
      "particle-steps/s; {} neighbour list builds; simulated {:.6g} s to t = {:.6g} s",
      seconds, system_.step - totals.startStep, total, seconds > 0 ? done / seconds : 0.0,
      seconds > 0 ? done * particles / seconds : 0.0, totals.builds,
      system_.time - totals.startTime, system_.time));
  if (totals.reducedThreadSteps > 0) {
    log.message(
        fmt::format("Other processes were using the CPUs: {} of {} steps ran on fewer "
                    "than {} threads (down to {})",
                    totals.reducedThreadSteps, system_.step - totals.startStep, threads.requested(),
                    totals.fewestThreads));
  }
  if (totals.fasterThreadSteps > 0) {
    log.message(fmt::format(
        "One thread was faster than {} for this scene (its steps are "
        "short): {} of {} steps ran on it",
        threads.requested(), totals.fasterThreadSteps, system_.step - totals.startStep));
  }
  if (world().parallel())
    log.message(exchangeSummary(system_.particles, done, seconds, totals.collectives));
  const std::int64_t lost = world().sum(system_.lostParticles);
  if (lost > 0) {
    log.message(fmt::format("Lost particles so far: {}", lost));
  }
}
}  // namespace

void runSteps(const RunEnvironment& env, const RunParams& params) {
  RunTotals totals;
  totals.startStep = env.system.step;
  totals.startTime = env.system.time;
  if (params.every <= 0) {
    Runner(env).run(params.steps, true, true, totals);
    return;
  }
  // run N every M "CMD": chunks of M steps with the commands in between, each chunk set up
  // anew so the commands may change the scene.
  for (std::int64_t done = 0; done < params.steps;) {
    const std::int64_t chunk = std::min(params.every, params.steps - done);
    Runner(env).run(chunk, done == 0, done + chunk == params.steps, totals);
    done += chunk;
    for (const auto& command : params.commands) env.executeLine(command);
  }
}

}  // namespace sph
