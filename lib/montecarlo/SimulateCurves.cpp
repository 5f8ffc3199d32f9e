// Curves by Monte Carlo: trials run with TrialRunner's free-running population loop and a round
// observer that adds integer counts (robots per role, their squares, states reached) per round.
#include "mrsc/montecarlo/SimulateCurves.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/montecarlo/Interval.hpp"
#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/montecarlo/Trial.hpp"
#include "mrsc/util/WorkerPool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace mrsc::mc {
namespace {

__extension__ using u128 = unsigned __int128;

// Integer sums over a set of trials: adding two is exact and order-free.
struct CurveTally {
  std::size_t R = 0, S = 0, T = 0;
  std::vector<std::uint64_t> count;    // [r * (T+1) + t]: robots of role r after t rounds, summed
  std::vector<u128> square;            // the same, squared
  std::vector<std::uint64_t> reached;  // [u * (T+1) + t]
  std::vector<std::uint64_t> success, failure;

  CurveTally(std::size_t roles, std::size_t states, std::size_t rounds)
      : R(roles), S(states), T(rounds), count(R * (T + 1), 0), square(R * (T + 1), 0), reached(S * (T + 1), 0), success(T + 1, 0),
        failure(T + 1, 0) {}
  void add(const CurveTally& o) {
    for (std::size_t i = 0; i < count.size(); ++i) count[i] += o.count[i], square[i] += o.square[i];
    for (std::size_t i = 0; i < reached.size(); ++i) reached[i] += o.reached[i];
    for (std::size_t i = 0; i <= T; ++i) success[i] += o.success[i], failure[i] += o.failure[i];
  }
};

class Recorder final : public TrialRunner::RoundObserver {
public:
  Recorder(CurveTally& tally, const TrialRunner& runner) : tally_(tally), runner_(runner) {}
  // Before a trial: round 0's allocation. The runner's reach list is the previous trial's until
  // the trial starts, so it is read from the first round on (its first entry is the start, round 0).
  void start(const std::vector<std::uint32_t>& roles) {
    record(0, roles);
    seen_ = 0;
  }
  void after_round(int round, StateId, const std::vector<std::uint32_t>& roles) override {
    record(static_cast<std::size_t>(round), roles);
    note_reached(static_cast<std::size_t>(round));
  }
  // A state first reached in round t counts for every t' >= t.
  void finish() {
    for (const auto& [u, t] : first_)
      for (std::size_t k = t; k <= tally_.T; ++k) ++tally_.reached[static_cast<std::size_t>(u) * (tally_.T + 1) + k];
    first_.clear();
  }

private:
  void record(std::size_t t, const std::vector<std::uint32_t>& roles) {
    for (std::size_t r = 0; r < tally_.R; ++r) {
      const std::uint64_t n = roles[r];
      tally_.count[r * (tally_.T + 1) + t] += n;
      tally_.square[r * (tally_.T + 1) + t] += static_cast<u128>(n) * n;
    }
  }
  void note_reached(std::size_t t) {
    const auto& reached = runner_.reached();
    for (; seen_ < reached.size(); ++seen_) first_.emplace_back(reached[seen_], seen_ == 0 ? 0 : t);
  }
  CurveTally& tally_;
  const TrialRunner& runner_;
  std::size_t seen_ = 0;
  std::vector<std::pair<StateId, std::size_t>> first_;
};

long double ld(u128 x) {
  return static_cast<long double>(static_cast<std::uint64_t>(x >> 64)) * 18446744073709551616.0L + static_cast<long double>(static_cast<std::uint64_t>(x));
}

}  // namespace

McCurves simulate_curves(const Model& model, const CurveOptions& options) {
  if (!model.population) throw InputError(SourceLoc{model.file, 0, 0}, "Monte Carlo curves are for population worlds (world.kind: population); for a task-graph model use the exact curves");
  if (options.trials < 1 || options.trials > 1'000'000'000ULL) throw InputError("--trials must be an integer between 1 and 10^9, got " + std::to_string(options.trials));
  if (options.rounds < 0 || options.rounds > 10'000'000) throw InputError("--rounds must be an integer between 0 and 10^7, got " + std::to_string(options.rounds));
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) throw InputError("--confidence must be strictly between 0 and 1");
  const auto started = std::chrono::steady_clock::now();
  const CompiledModel compiled = compile(model);
  const std::size_t R = static_cast<std::size_t>(compiled.roles), S = static_cast<std::size_t>(compiled.state_count),
                    T = static_cast<std::size_t>(options.rounds);
  // As simulate: at most max_threads() (4 per hardware thread), so --threads 1024 cannot exhaust the process.
  const int threads = std::min(options.threads > 0 ? options.threads : std::min(hardware_threads(), 64), max_threads());
  constexpr std::uint64_t kBlock = 64;
  const std::uint64_t blocks = (options.trials + kBlock - 1) / kBlock;
  std::atomic<std::uint64_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  CurveTally total(R, S, T);
  auto worker = [&] {
    try {
      TrialRunner runner(compiled);
      CurveTally mine(R, S, T);
      Recorder recorder(mine, runner);
      for (;;) {
        const std::uint64_t b = next.fetch_add(1);
        if (b >= blocks) break;
        for (std::uint64_t i = b * kBlock; i < std::min(options.trials, (b + 1) * kBlock); ++i) {
          recorder.start(compiled.initial_roles);
          if (T == 0) {  // round 0 only: the initial allocation, the start reached
            ++mine.reached[static_cast<std::size_t>(compiled.start) * (T + 1)];
            continue;
          }
          // Round 0's reach (the start) is recorded by start(); the runner adds the rest.
          const TrialRunner::Summary s = runner.run(options.seed, i, static_cast<int>(T), &recorder, true);
          recorder.finish();
          if (s.outcome == TrialOutcome::Success || s.outcome == TrialOutcome::Failure)
            for (std::size_t k = static_cast<std::size_t>(s.rounds); k <= T; ++k)
              ++(s.outcome == TrialOutcome::Success ? mine.success : mine.failure)[k];
        }
      }
      std::lock_guard lock(mutex);
      total.add(mine);
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  McCurves out;
  out.rounds = options.rounds;
  out.trials = options.trials;
  out.seed = options.seed;
  out.threads = threads;
  out.confidence = options.confidence;
  for (std::size_t r = 0; r < R; ++r) out.roles.push_back(compiled.world->role_name(static_cast<RoleId>(r)));
  const long double n = static_cast<long double>(options.trials), N = model.robots;
  const double z = two_sided_z(options.confidence);
  out.share_mean.assign(R, std::vector<double>(T + 1));
  out.share_sd = out.share_half_width = out.share_mean;
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t t = 0; t <= T; ++t) {
      const long double m1 = static_cast<long double>(total.count[r * (T + 1) + t]) / n / N;
      const long double m2 = ld(total.square[r * (T + 1) + t]) / n / (N * N);
      const long double var = std::max<long double>(0.0L, m2 - m1 * m1);
      const long double sample_var = options.trials > 1 ? var * n / (n - 1) : 0.0L;
      out.share_mean[r][t] = static_cast<double>(m1);
      out.share_sd[r][t] = static_cast<double>(std::sqrt(var));
      out.share_half_width[r][t] = static_cast<double>(z * std::sqrt(sample_var / n));
    }
  out.reached.assign(S, std::vector<std::uint64_t>(T + 1));
  for (std::size_t u = 0; u < S; ++u)
    for (std::size_t t = 0; t <= T; ++t) out.reached[u][t] = total.reached[u * (T + 1) + t];
  out.success = total.success;
  out.failure = total.failure;
  out.robot_rounds = options.trials * static_cast<std::uint64_t>(T) * static_cast<std::uint64_t>(model.robots);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace mrsc::mc
