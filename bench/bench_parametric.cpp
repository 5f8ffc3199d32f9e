// Google Benchmark of analyze --parametric (issue 11's target: the rational function of Task 1 with
// Table 5.1 at 2 robots in one parameter in <= 5 s): build in RatFun, eliminate, check.
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/Parametric.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

// Task 1 with Table 5.1 (deterministic Act, no IState, no Comm). When the construction front end
// declares misread_flush, that is the parameter; until then the placement success of a flush
// landmark (every outcome 0.985 : 0.015 written place_flush : 1 - place_flush) stands in.
mrsc::Model task1(std::string& parameter) {
  mrsc::Model m = mrsc::read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/construction/task1-dact-nois-nocomm.yaml").model;
  m.robots = 2;
  if (mrsc::find_parameter(m, "misread_flush")) {
    parameter = "misread_flush";
    return m;
  }
  parameter = "place_flush";
  const mpq_class nominal(197, 200);  // 0.985, in lowest terms (mpq comparisons need canonical values)
  m.parameters.push_back(mrsc::Parameter{parameter, nominal, std::nullopt, std::nullopt, mrsc::SourceLoc{}, nominal});
  const std::vector<std::string> names = mrsc::parameter_names(m);
  auto expression = [&](const char* text) {
    std::string why;
    auto e = mrsc::Expression::parse(text, names, &why);
    std::vector<mpq_class> point = mrsc::current_point(m);
    return mrsc::Probability::from_expression(std::make_shared<const mrsc::Expression>(*e), e->evaluate(point));
  };
  for (auto& effects : m.world.P.by_state)
    for (auto& e : effects)
      for (auto& o : e.outcomes) {
        if (o.p.exact() == nominal) o.p = expression("place_flush");
        else if (o.p.exact() == 1 - nominal) o.p = expression("1 - place_flush");
      }
  return m;
}

void BM_Task1Table51OneParameter(benchmark::State& state) {
  std::string parameter;
  const mrsc::Model m = task1(parameter);
  mrsc::ParametricOptions o;
  o.parameters = {parameter};
  mrsc::ParametricResult r;
  for (auto _ : state) {
    r = mrsc::parametric_analysis(m, o);
    benchmark::DoNotOptimize(r.states);
  }
  state.SetLabel(parameter + ": " + r.p_success.sympy().substr(0, 60) + "...");
  state.counters["states"] = r.states;
  state.counters["build_s"] = r.build_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["check_s"] = r.check_seconds;
  state.counters["num_degree"] = r.p_success.numerator_degree();
  state.counters["den_degree"] = r.p_success.denominator_degree();
}

}  // namespace

BENCHMARK(BM_Task1Table51OneParameter)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
