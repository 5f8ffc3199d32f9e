// Google Benchmark of the multi-foraging domain (docs/foraging.md): the three controllers' exact
// analysis at N = 10 from the parsed file, Monte Carlo curves at N = 40, and the mean-field curve.
#include "mrsc/montecarlo/SimulateCurves.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/analysis/MeanField.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

mrsc::Model load(const std::string& name) {
  return mrsc::read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/foraging/" + name).model;
}

const char* kControllers[] = {"dact-nois-nocomm.yaml", "dact-is-nocomm.yaml", "dact-nois-comm.yaml"};

// End to end as `mrsc analyze` does it: read the file, build the chain, solve it.
void BM_ForagingExact(benchmark::State& state) {
  const std::string name = kControllers[state.range(0)];
  mrsc::AnalysisResult r;
  for (auto _ : state) {
    mrsc::Model m = load(name);
    r = mrsc::analyze(m, mrsc::AnalysisOptions{});
    const double& p = r.p_success.value;
    benchmark::DoNotOptimize(p);
  }
  state.SetLabel(name);
  state.counters["states"] = r.states;
  state.counters["transitions"] = static_cast<double>(r.transitions);
  state.counters["p_success"] = r.p_success.value;
}

// The dissertation's size: 10 000 trials of 500 rounds with 40 robots, on every hardware thread.
void BM_ForagingMonteCarlo40(benchmark::State& state) {
  const std::string name = kControllers[state.range(0)];
  mrsc::Model m = load(name);
  m.robots = 40;
  mrsc::mc::CurveOptions o;
  o.trials = 10000;
  o.rounds = 500;
  mrsc::mc::McCurves c;
  for (auto _ : state) {
    c = mrsc::mc::simulate_curves(m, o);
    const double& x = c.share_mean[0][500];
    benchmark::DoNotOptimize(x);
  }
  state.SetLabel(name);
  state.counters["threads"] = c.threads;
  state.counters["robot_rounds/s"] = benchmark::Counter(static_cast<double>(c.robot_rounds), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ForagingMeanField(benchmark::State& state) {
  const mrsc::Model m = load(kControllers[state.range(0)]);
  for (auto _ : state) {
    const mrsc::MeanFieldCurves f = mrsc::mean_field(m, 500);
    const double& x = f.share[0][500];
    benchmark::DoNotOptimize(x);
  }
  state.SetLabel(kControllers[state.range(0)]);
}

}  // namespace

BENCHMARK(BM_ForagingExact)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForagingMonteCarlo40)->DenseRange(0, 2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ForagingMeanField)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
