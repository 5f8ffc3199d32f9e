// Google Benchmark of the exact engine: chain build (states/s) and solve time for growing N, on a
// stateless controller (N = 2..1000) and on internal-state controllers with 8 values (N = 2..32).
#include "parse/ModelReader.hpp"
#include "verifier/analysis/Analysis.hpp"
#include "verifier/chain/AbsorbingChain.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using mrsc::Model;

std::string source(const char* rel) { return std::string(MRSC_SOURCE_DIR) + "/" + rel; }

Model load(const char* rel) { return mrsc::read_model_file(source(rel)).model; }

// An internal-state controller with 8 values that tracks an 8-stage linear task: every stage S_k
// shows a landmark <L_k> seen nowhere else and a shared <work>; a robot that sees <L_k> sets its
// internal state to m_k (from any value) and does stage k's action only on <work> while in m_k.
// Robots can lag behind the task, so count vectors spread over several values.
Model tracker(int robots) {
  std::string y = "format: mrsc/1\nrobots: " + std::to_string(robots) + "\nworld:\n  unlisted: stay\n  states:\n";
  for (int k = 0; k < 8; ++k) {
    y += "    S" + std::to_string(k) + ":\n      observe: {\"<L" + std::to_string(k) + ">\": 0.3, \"<work>\": 0.2}\n";
    y += "      act: {\"<a" + std::to_string(k) + ">\": {" + (k < 7 ? "S" + std::to_string(k + 1) : std::string("T")) + ": 0.9, fail: 0.1}}\n";
  }
  y += "task:\n  start: S0\n  terminal: [T]\n  edges: [";
  for (int k = 0; k < 8; ++k) y += std::string(k ? ", " : "") + "[S" + std::to_string(k) + ", " + (k < 7 ? "S" + std::to_string(k + 1) : std::string("T")) + "]";
  y += "]\ncontroller:\n  istate:\n";
  for (int k = 1; k < 8; ++k) y += "    - \"IState(*, <L" + std::to_string(k) + ">, m" + std::to_string(k) + ")\"\n";
  y += "  act:\n";
  for (int k = 0; k < 8; ++k) y += "    - \"Act(<work>, m" + std::to_string(k) + ", {}, <a" + std::to_string(k) + ">)\"\n";
  return mrsc::read_model_string(y, "tracker").model;
}

void report(benchmark::State& state, const mrsc::AnalysisResult& r) {
  state.counters["states"] = r.states;
  state.counters["transitions"] = static_cast<double>(r.transitions);
  state.counters["states/s"] = benchmark::Counter(r.states / r.build_seconds);
  state.counters["build_s"] = r.build_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["p_success"] = r.p_success.value;
}

void analyze_model(benchmark::State& state, Model m) {
  m.robots = static_cast<int>(state.range(0));
  mrsc::AnalysisResult r;
  for (auto _ : state) {
    r = mrsc::analyze(m, {});
    benchmark::DoNotOptimize(r.p_success.value);
  }
  report(state, r);
}

void BM_StatelessAliasing(benchmark::State& state) { analyze_model(state, load("examples/aliasing/stateless.yaml")); }
void BM_Task1Stateless(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-nois-nocomm.yaml")); }
void BM_Task1Probabilistic(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-pact-nois-nocomm.yaml")); }
void BM_Task1Communication(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-nois-comm.yaml")); }
void BM_Task1InternalState(benchmark::State& state) { analyze_model(state, load("examples/construction/task1-dact-is-nocomm.yaml")); }
void BM_Tracker8(benchmark::State& state) { analyze_model(state, tracker(2)); }

}  // namespace

BENCHMARK(BM_StatelessAliasing)->RangeMultiplier(10)->Range(2, 1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Stateless)->Arg(2)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Probabilistic)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1Communication)->Arg(8)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1InternalState)->Arg(2)->Arg(4)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Tracker8)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(24)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
