// Google Benchmark of the exact engine: chain build (states/s) and solve time for growing N, on a
// stateless controller (N = 2..1000) and on internal-state controllers with 8 values (N = 2..32),
// with and without lumping internal states, on one thread and on all (BuildOptions::threads).
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using mrsc::Model;

std::string source(const char* rel) { return std::string(MRSC_SOURCE_DIR) + "/" + rel; }

Model load(const char* rel) { return mrsc::read_model_file(source(rel)).model; }

void report(benchmark::State& state, const mrsc::AnalysisResult& r) {
  state.counters["states"] = r.states;
  state.counters["transitions"] = static_cast<double>(r.transitions);
  state.counters["states/s"] = benchmark::Counter(r.states / r.build_seconds);
  state.counters["build_s"] = r.build_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["p_success"] = r.p_success.value;
}

void analyze_model(benchmark::State& state, Model m, bool lump = true, int threads = 1) {
  m.robots = static_cast<int>(state.range(0));
  mrsc::AnalysisOptions o;
  o.build.lump = lump;
  o.build.threads = threads;
  mrsc::AnalysisResult r;
  for (auto _ : state) {
    r = mrsc::analyze(m, o);
    // The const overload: Debian's Google Benchmark 1.7.1 binds a non-const double to a general
    // register ("+r,m") and hands back garbage, which then showed as p_success in the report.
    const double& p = r.p_success.value;
    benchmark::DoNotOptimize(p);
  }
  report(state, r);
}

void BM_StatelessAliasing(benchmark::State& state) { analyze_model(state, load("examples/aliasing/stateless.yaml")); }
void BM_Task1Stateless(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-nois-nocomm.yaml")); }
void BM_Task1Probabilistic(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-pact-nois-nocomm.yaml")); }
void BM_Task1Communication(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-nois-comm.yaml")); }
void BM_Task1InternalState(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-is-nocomm.yaml")); }
// The same chain built on every hardware thread (analyze's default --threads 0).
void BM_Task1InternalStateAllThreads(benchmark::State& state) {
  analyze_model(state, load("examples/construction/task1-dact-is-nocomm.yaml"), true, 0);
}
// examples/tracker/tracker8.yaml: 8 internal state values, robots that lag behind lumped together.
void BM_Tracker8(benchmark::State& state) { analyze_model(state, load("examples/tracker/tracker8.yaml")); }
// The same two internal-state controllers with --no-lumping: what lumping buys.
void BM_Task1InternalStateUnlumped(benchmark::State& state) {
  analyze_model(state, load("examples/construction/task1-dact-is-nocomm.yaml"), false);
}
void BM_Tracker8Unlumped(benchmark::State& state) { analyze_model(state, load("examples/tracker/tracker8.yaml"), false); }

}  // namespace

BENCHMARK(BM_StatelessAliasing)->RangeMultiplier(10)->Range(2, 1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Stateless)->Arg(2)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Probabilistic)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Communication)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1InternalState)->Arg(2)->Arg(4)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Task1InternalStateAllThreads)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Tracker8)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(24)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Task1InternalStateUnlumped)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Tracker8Unlumped)->Arg(2)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
