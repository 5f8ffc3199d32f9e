// Throughput of the Monte Carlo engine (lib/montecarlo) in robot-rounds per second: the aliasing
// examples and a long-trial chain model with every rule kind. docs/performance.md quotes it.
#include "mrsc/montecarlo/Simulate.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <benchmark/benchmark.h>

#include <string>
#include <thread>

using namespace mrsc;

namespace {

Probability P(long num, long den) { return Probability(mpq_class(num, den)); }

// A chain S0 -> S1 -> ... -> S{length} (terminal). Every state gives <x> 1/20, <y> 9/20, <z> 1/2.
// IState(m0, <y>, m1) = 1, IState(m1, <z>, m0) = 1/2; Comm(<z>, c0) = 1; Act(<x>, m1, {}, <a>) = 1/2,
// then Act(<x>, *, {c0}, <a>) = 1. <a> moves one step on with 9/10, stays with 1/10; never fails.
// Trials are long (about length / (N / 20) rounds), so the round itself is what is timed.
Model chain(int length, int robots) {
  Model m;
  m.name = "bench chain";
  m.robots = robots;
  for (int i = 0; i <= length; ++i) m.world.states.intern("S" + std::to_string(i));
  const ObsId x = m.world.observations.intern("<x>"), y = m.world.observations.intern("<y>"),
              z = m.world.observations.intern("<z>");
  const ActionId a = m.world.actions.intern("<a>");
  m.world.action_specs.resize(1);
  m.world.P.unlisted = UnlistedPolicy::Fail;
  m.world.O.by_state.resize(static_cast<std::size_t>(length + 1));
  m.world.P.by_state.resize(static_cast<std::size_t>(length + 1));
  for (int i = 0; i < length; ++i) {
    auto& o = m.world.O.by_state[static_cast<std::size_t>(i)];
    o.push_back({x, P(1, 20), {}});
    o.push_back({y, P(9, 20), {}});
    o.push_back({z, P(1, 2), {}});
    ActionEffect e;
    e.action = a;
    Outcome next;
    next.kind = Outcome::Kind::Task;
    next.target = i + 1;
    next.p = P(9, 10);
    Outcome stay;
    stay.kind = Outcome::Kind::Stay;
    stay.p = P(1, 10);
    e.outcomes = {next, stay};
    m.world.P.by_state[static_cast<std::size_t>(i)].push_back(e);
    m.task.edges.push_back({i, i + 1, {}});
  }
  m.task.start = 0;
  m.task.terminals = {length};
  m.task.finalize(length + 1);
  Controller c;
  c.istates.intern("m0");
  c.istates.intern("m1");
  c.messages.intern("c0");
  c.istate.push_back({0, y, 1, Probability::one(), {}});
  c.istate.push_back({1, z, 0, P(1, 2), {}});
  c.comm.push_back({z, 0, Probability::one(), {}});
  c.act.push_back({x, 1, {}, a, P(1, 2), {}});
  c.act.push_back({x, kAnyIState, {0}, a, Probability::one(), {}});
  m.controller = c;
  return m;
}

void run(benchmark::State& state, const Model& model, std::uint64_t trials, int threads) {
  const mc::CompiledModel compiled = mc::compile(model);
  mc::SimulationOptions o;
  o.trials = trials;
  o.threads = threads;
  std::uint64_t robot_rounds = 0, seed = 1;
  for (auto _ : state) {
    o.seed = seed++;
    const mc::SimulationResult r = mc::simulate(compiled, o);
    robot_rounds += r.rounds_simulated * static_cast<std::uint64_t>(model.robots);
    benchmark::DoNotOptimize(r.successes);
  }
  state.counters["robot_rounds_per_s"] = benchmark::Counter(static_cast<double>(robot_rounds), benchmark::Counter::kIsRate);
  state.counters["threads"] = threads;
  // Per iteration: with one iteration (--benchmark_min_time tiny) it divides a callgrind count.
  state.counters["robot_rounds"] = benchmark::Counter(static_cast<double>(robot_rounds), benchmark::Counter::kAvgIterations);
}

int all_threads() {
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

// range(0) = robots, range(1) = threads (0: all).
void BM_Chain(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const int threads = state.range(1) == 0 ? all_threads() : static_cast<int>(state.range(1));
  run(state, chain(50, robots), 2000 / static_cast<std::uint64_t>(robots) + 20, threads);
}
BENCHMARK(BM_Chain)->ArgsProduct({{1, 4, 16, 64}, {1, 0}})->UseRealTime()->Unit(benchmark::kMillisecond);

// BM_Chain with 16 times the trials per simulate() call, for the thread scaling: at 64 robots a
// BM_Chain call is under a millisecond of work, so what one call costs besides its trials (starting
// the threads, their runners and counts, joining, the summary) weighs on the comparison.
void BM_ChainScaling(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const int threads = state.range(1) == 0 ? all_threads() : static_cast<int>(state.range(1));
  run(state, chain(50, robots), 16 * (2000 / static_cast<std::uint64_t>(robots) + 20), threads);
}
BENCHMARK(BM_ChainScaling)->ArgsProduct({{1, 4, 16, 64}, {1, 0}})->UseRealTime()->Unit(benchmark::kMillisecond);

// What a simulate() call costs besides its trials: 64 trials of the chain model at 64 robots (about
// 0.37 ms on one thread), on one thread and on every thread. On two threads a call hands
// a block to a parked worker and waits for it (WorkerPool.hpp): their wake-ups are what this times.
void BM_ChainCall(benchmark::State& state) {
  const int threads = state.range(0) == 0 ? all_threads() : static_cast<int>(state.range(0));
  run(state, chain(50, 64), 64, threads);
}
BENCHMARK(BM_ChainCall)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMicrosecond);

void BM_AliasingInternalState(benchmark::State& state) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/aliasing/internal-state.yaml").model;
  m.robots = static_cast<int>(state.range(0));
  run(state, m, 100000, 1);
}
BENCHMARK(BM_AliasingInternalState)->Arg(3)->Arg(10)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
