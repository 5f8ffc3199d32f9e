// Runs the trials of a simulation on pooled worker threads, in blocks of consecutive trial indices,
// and turns the integer counts into estimates and intervals. The calling thread reports progress,
// or runs trials itself when there is nothing to report or watch.
#include "mrsc/montecarlo/Simulate.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/util/WorkerPool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <exception>
#include <stdexcept>
#include <map>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

namespace mrsc::mc {
namespace {

long double to_long_double(u128 x) {
  return static_cast<long double>(static_cast<std::uint64_t>(x >> 64)) * 18446744073709551616.0L +
         static_cast<long double>(static_cast<std::uint64_t>(x));
}

int hardware_threads() { return std::min(mrsc::hardware_threads(), 256); }  // asked once (WorkerPool.hpp)

int resolve_threads(int requested) {
  if (requested > 0) return std::min(requested, max_threads());
  return hardware_threads();
}

std::string number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

int max_threads() { return std::min(1024, std::max(4, 4 * hardware_threads())); }

std::string_view stop_rule_name(StopRule rule) {
  switch (rule) {
    case StopRule::Trials: return "trials";
    case StopRule::Hoeffding: return "hoeffding";
    case StopRule::Paper: return "paper";
  }
  return "?";
}

void validate(const SimulationOptions& o) {
  if (!(o.confidence > 0.0 && o.confidence < 1.0))
    throw InputError("--confidence must be a number strictly between 0 and 1, got " + number(o.confidence));
  if (o.max_rounds < 1 || o.max_rounds > kMaxMaxRounds)
    throw InputError("--max-rounds must be an integer between 1 and " + std::to_string(kMaxMaxRounds) + ", got " +
                     std::to_string(o.max_rounds));
  if (o.threads < 0 || o.threads > 1024)
    throw InputError("--threads must be an integer between 1 and 1024, got " + std::to_string(o.threads));
  switch (o.stop) {
    case StopRule::Trials:
      if (o.trials < 1 || o.trials > kMaxTrials)
        throw InputError("--trials must be an integer between 1 and 10^12, got " + std::to_string(o.trials));
      break;
    case StopRule::Hoeffding: {
      if (!(o.precision > 0.0 && o.precision < 1.0))
        throw InputError("--precision must be a number strictly between 0 and 1, got " + number(o.precision));
      const std::uint64_t n = hoeffding_trials(o.precision, o.confidence);
      if (n > kMaxTrials)
        throw InputError("--precision " + number(o.precision) + " at confidence " + number(o.confidence) + " needs " +
                         std::to_string(n) + " trials, more than the limit of 10^12");
      break;
    }
    case StopRule::Paper:
      if (!(o.precision >= kPaperMinPrecision && o.precision < 1.0))
        throw InputError("--precision with --stop paper must be a number from 1e-6 up to (not including) 1, got " +
                         number(o.precision));
      break;
  }
  if (!(o.progress_interval > 0.0)) throw InputError("the progress interval must be positive");
}

double SimulationResult::reach_fraction(StateId s) const {
  return trials == 0 ? 0.0 : static_cast<double>(reached.at(static_cast<std::size_t>(s))) / static_cast<double>(trials);
}

double SimulationResult::terminal_fraction(StateId s) const {
  return trials == 0 ? 0.0 : static_cast<double>(ended_in.at(static_cast<std::size_t>(s))) / static_cast<double>(trials);
}

SimulationResult simulate(const Model& model, const SimulationOptions& options) {
  validate(options);
  const CompiledModel compiled = compile(model);
  SimulationResult r = simulate(compiled, options);
  r.tiny_probability = first_tiny_probability(model);
  return r;
}

SimulationResult simulate(const CompiledModel& model, const SimulationOptions& options) {
  validate(options);
  const auto started = std::chrono::steady_clock::now();
  const int threads = resolve_threads(options.threads);
  const bool paper = options.stop == StopRule::Paper;
  const std::uint64_t target = planned_trials(options);
  // This process's trials: all of them, or its share of a distributed run (MPI ranks, --shard).
  const TrialRange range = options.distribution ? options.distribution->part({0, target}, paper) : TrialRange{0, target};
  if (paper && range != TrialRange{0, target})
    throw std::logic_error("simulate: the paper rule decides on prefixes of every trial and cannot run a share of them");
  // Blocks of consecutive trial indices. Their size matters for the paper rule only (it checks
  // at block ends); otherwise it just spreads the work.
  const std::uint64_t block = paper ? kPaperBatch
                                    : std::clamp<std::uint64_t>(range.size() / (static_cast<std::uint64_t>(threads) * 16), 1, 4096);
  const std::uint64_t block_count = (range.size() + block - 1) / block;

  // Each on its own cache line: `interrupted` is read before every trial and `next_block`, `done`
  // written after every block, by every worker.
  alignas(64) std::atomic<std::uint64_t> next_block{0};
  alignas(64) std::atomic<bool> stop{false};
  alignas(64) std::atomic<bool> interrupted{false};  // stop was asked from outside (stop_condition): keep what was done
  alignas(64) std::atomic<std::uint64_t> done{0};
  alignas(64) std::atomic<std::uint64_t> done_successes{0};
  std::mutex mutex;
  std::condition_variable wake;
  int running = 0;  // workers started and not yet finished
  std::exception_ptr error;
  TrialCounts total(model.state_count);
  std::map<std::uint64_t, TrialCounts> pending;  // paper rule: finished blocks not yet taken in order

  auto worker = [&] {
    try {
      TrialRunner runner(model);
      TrialCounts mine(model.state_count);
      while (!stop.load(std::memory_order_relaxed)) {
        const std::uint64_t b = next_block.fetch_add(1);
        if (b >= block_count) break;
        const std::uint64_t first = range.first + b * block, last = std::min(range.last, first + block);
        // The paper rule takes each block's counts in order; otherwise they go straight into this
        // thread's (sums of integers: the same whatever the order). A stop finishes the trial under
        // way only: a block can be long.
        if (paper) {
          TrialCounts t(model.state_count);
          runner.run_block(options.seed, first, last, options.max_rounds, t, &interrupted);
          done.fetch_add(t.trials, std::memory_order_relaxed);
          done_successes.fetch_add(t.successes, std::memory_order_relaxed);
          if (!interrupted) {
            std::lock_guard lock(mutex);
            pending.emplace(b, std::move(t));
            wake.notify_all();
          } else {
            mine.add(t);  // an interrupted run keeps every trial done, in order or not
          }
        } else {
          const std::uint64_t successes = mine.successes;
          const std::uint64_t n = runner.run_block(options.seed, first, last, options.max_rounds, mine, &interrupted);
          done.fetch_add(n, std::memory_order_relaxed);
          done_successes.fetch_add(mine.successes - successes, std::memory_order_relaxed);
        }
      }
      std::lock_guard lock(mutex);
      total.add(mine);
      --running;
      wake.notify_all();
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
      --running;
      wake.notify_all();
    }
  };

  // Pooled threads (WorkerPool.hpp): whatever happens on this thread (a throwing progress callback,
  // a thread that cannot start), the workers are stopped and waited for before the frame is left.
  // (Locals go in reverse order: the stop flag is raised first, then the group waits.)
  JobGroup pool;
  struct StopOnExit {
    std::atomic<bool>& stop;
    ~StopOnExit() { stop = true; }
  } stop_on_exit{stop};
  // With nothing to watch (no progress report, no stop condition, not the paper rule) the calling
  // thread is one of the workers: a thread fewer to start and to wake, none at all for one thread,
  // which is what a short run (a few milliseconds of trials) loses most time to.
  const bool caller_works = !options.progress && !options.stop_condition && !paper;
  pool.reserve(static_cast<std::size_t>(threads));
  int started_threads = 0;
  for (int t = caller_works ? 1 : 0; t < threads; ++t) {
    {
      std::lock_guard lock(mutex);
      ++running;
    }
    try {
      pool.launch(worker);
      ++started_threads;
    } catch (const std::system_error& e) {
      // The system refuses more threads (a process or memory limit): go on with those that started.
      {
        std::lock_guard lock(mutex);
        --running;
      }
      if (started_threads == 0 && !caller_works)
        throw ResourceError(std::string("could not start a worker thread for the simulation: ") + e.what() + " (lower --threads)");
      break;
    }
  }

  if (caller_works) {
    {
      std::lock_guard lock(mutex);
      ++running;
    }
    worker();
    ++started_threads;
  }

  // The calling thread: takes the paper rule's blocks in index order and reports progress.
  {
    std::uint64_t next_in_order = 0;
    double previous_estimate = 0.0;
    auto last_report = started;
    std::unique_lock lock(mutex);
    while (true) {
      const auto interval = std::chrono::duration<double>(options.progress_interval);
      // Once stopped, later blocks are not waited for (nor taken): waking for them would spin
      // while holding the mutex the workers need to finish.
      wake.wait_for(lock, interval, [&] { return running == 0 || (paper && !stop && pending.count(next_in_order)); });
      while (paper && !stop) {
        auto it = pending.find(next_in_order);
        if (it == pending.end()) break;
        total.add(it->second);
        pending.erase(it);
        ++next_in_order;
        const double estimate = static_cast<double>(total.successes) / static_cast<double>(total.trials);
        if (next_in_order >= 2 && std::fabs(estimate - previous_estimate) < options.precision) stop = true;
        previous_estimate = estimate;
      }
      if (running == 0) break;
      if (options.stop_condition && !interrupted && options.stop_condition->stop_requested()) {
        interrupted = true;
        stop = true;
      }
      const auto now = std::chrono::steady_clock::now();
      if (options.progress && now - last_report >= interval) {
        last_report = now;
        SimulationProgress p;
        p.trials_done = done.load();
        p.trials_target = paper ? 0 : range.size();
        p.successes = done_successes.load();
        p.seconds = std::chrono::duration<double>(now - started).count();
        lock.unlock();
        options.progress(p);
        lock.lock();
      }
    }
  }
  pool.wait();
  if (error) std::rethrow_exception(error);
  // Paper rule, interrupted: the blocks done but not yet taken in order count too.
  if (interrupted)
    for (const auto& [b, t] : pending) total.add(t);

  RunFlags flags{started_threads, interrupted.load(), interrupted && options.stop_condition && options.stop_condition->interrupted()};
  if (options.distribution) options.distribution->combine(total, flags);

  SimulationResult r = summarize(total, model.robots, options);
  r.threads = flags.threads;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (flags.interrupted) {
    r.interrupted = true;
    r.interrupted_by_signal = flags.interrupted_by_signal;
    // Stopped here, or only on another process of a distributed run (the flags were combined).
    const std::string why = interrupted && options.stop_condition
                                ? options.stop_condition->stop_message("simulating")
                                : std::string(flags.interrupted_by_signal ? "interrupted" : "the time limit (--time-limit) was reached") +
                                      " on another process while simulating";
    r.stopped_by = why + "; " + std::to_string(r.trials) + " trials done";
  }
  return r;
}

SimulationResult summarize(const TrialCounts& total, int robots, const SimulationOptions& options) {
  SimulationResult r;
  r.robots = robots;
  r.seed = options.seed;
  r.max_rounds = options.max_rounds;
  r.stop = options.stop;
  r.precision = options.stop == StopRule::Trials ? 0.0 : options.precision;
  r.confidence = options.confidence;
  r.trials = total.trials;
  r.successes = total.successes;
  r.failures = total.failures;
  r.timeouts = total.timeouts;
  r.stuck = total.stuck;
  r.p_success = proportion_interval(options.interval, r.successes, r.trials, options.confidence);
  r.p_failure = proportion_interval(options.interval, r.failures, r.trials, options.confidence);
  r.p_timeout = proportion_interval(options.interval, r.timeouts, r.trials, options.confidence);
  r.rounds = normal_mean_interval(total.ended, to_long_double(total.rounds_sum), to_long_double(total.rounds_squares),
                                  options.confidence);
  r.reached = total.reached;
  r.ended_in = total.ended_in;
  r.rounds_simulated = total.rounds_simulated;
  return r;
}

std::uint64_t planned_trials(const SimulationOptions& options) {
  switch (options.stop) {
    case StopRule::Trials: return options.trials;
    case StopRule::Hoeffding: return hoeffding_trials(options.precision, options.confidence);
    case StopRule::Paper: return kMaxTrials;
  }
  return options.trials;
}

}  // namespace mrsc::mc
