// Google Benchmark of the guaranteed bounds (docs/exact-analysis.md, bounds): Task 1 with the Table
// 5.2 controller at 2 robots, P(success) and E[rounds] bounded over misread_flush and misread_corner at +-20%.
#include "mrsc/api/Facade.hpp"
#include "mrsc/model/Parameters.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

namespace {

// The target: gap <= 1e-3 in <= 10 s (issue 11).
void BM_BoundsTask1Table52(benchmark::State& state) {
  const std::string dir = std::string(MRSC_SOURCE_DIR) + "/examples/construction/";
  mrsc::ConstructionOptions co;
  co.controller = dir + "controllers/task1-dact-is-nocomm.yaml";
  mrsc::AnalyzeReport rep;
  for (auto _ : state) {
    mrsc::LoadedModel model = mrsc::load_construction(dir + "task1.yaml", co);
    mrsc::set_robots(model, 2);
    mrsc::AnalyzeRequest request;
    for (const char* name : {"misread_flush", "misread_corner"}) {
      const auto id = mrsc::find_parameter(model.model, name);
      const double v = model.model.parameters.at(static_cast<std::size_t>(*id)).nominal.get_d();
      request.param_ranges.push_back(std::string(name) + "=" + std::to_string(0.8 * v) + ":" + std::to_string(1.2 * v));
    }
    request.bound_gap = 1e-3;
    rep = mrsc::analyze(std::move(model), request);
    const double low = rep.bounds->success.low;  // a copy: DoNotOptimize may move its operand through a register
    benchmark::DoNotOptimize(low);
  }
  const mrsc::BoxBoundsResult& b = *rep.bounds;
  std::fprintf(stderr, "P(success) in [%.12g, %.12g], worst %.12g, best %.12g, %d boxes, %d evaluations\n", b.success.low, b.success.high,
               b.worst.p_success, b.best.p_success, b.boxes, b.evaluations);
  std::fprintf(stderr, "E[rounds] in [%.12g, %.12g], relative gap %.3g, %d of the boxes for it\n", b.rounds.low, b.rounds.high,
               std::max(b.rounds_gap_low, b.rounds_gap_high), b.rounds_boxes);
  state.counters["low"] = b.success.low;
  state.counters["high"] = b.success.high;
  state.counters["gap"] = std::max(b.gap_low, b.gap_high);
  state.counters["boxes"] = b.boxes;
  state.counters["states"] = rep.result.states;
}
BENCHMARK(BM_BoundsTask1Table52)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
