// Named parameters in the model file (docs/model-format.md, "Parameters"): expressions read at the
// nominal point, moved to other points (checked against a literal model written by hand), the range
// checks with the breaking point named, the writer round trip and the --param settings.
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/parse/ParameterValidate.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace mrsc;

namespace {

// A model over two parameters; `{PARAMS}`, `{OBS}` and `{ACT}` are replaced per case.
std::string model_text(const std::string& params, const std::string& obs, const std::string& act) {
  return "format: mrsc/1\nrobots: 1\nparameters:\n" + params +
         "world:\n  states:\n    S0:\n      observe: {x: " + obs + ", y: \"1 - misread\"}\n      act: {a: " + act +
         "}\ntask: {start: S0, terminal: [T], edges: [[S0, T]]}\n"
         "controller:\n  act:\n    - \"Act(x, *, {}, a) = 1 - p_slip / 2\"\n";
}

const std::string kParams = "  misread: {value: 0.115, range: [0.05, 0.2]}\n  p_slip: 0.01\n";
const std::string kObs = "misread";
const std::string kAct = "{T: \"0.985 * (1 - p_slip)\", fail: \"1 - 0.985 * (1 - p_slip)\"}";

Model read(const std::string& text) { return read_model_string(text, "m.yaml").model; }

std::string error_of(const std::string& text) {
  try {
    read_model_string(text, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no error for:\n" << text);
  return "";
}

// Every probability of both models, in visiting order, has the same exact value.
void check_same_values(const Model& a, const Model& b) {
  std::vector<mpq_class> va, vb;
  for_each_probability(a, [&](const Probability& p) { va.push_back(p.exact()); });
  for_each_probability(b, [&](const Probability& p) { vb.push_back(p.exact()); });
  CHECK(va == vb);
}

}  // namespace

TEST_CASE("probabilities written over parameters take their nominal values", "[parameters]") {
  const Model m = read(model_text(kParams, kObs, kAct));
  REQUIRE(m.parameters.size() == 2);
  CHECK(m.parameters[0].name == "misread");
  CHECK(m.parameters[0].nominal == mpq_class(23, 200));
  CHECK(m.parameters[0].low == mpq_class(1, 20));
  CHECK_FALSE(m.parameters[1].low);
  const auto& obs = m.world.O.of(0);
  CHECK(obs[0].p.exact() == mpq_class(23, 200));
  CHECK(obs[1].p.exact() == mpq_class(177, 200));
  REQUIRE(obs[1].p.expression());
  CHECK(obs[1].p.expression()->text() == "1 - misread");
  CHECK(m.controller->act[0].p.exact() == mpq_class(199, 200));
  CHECK(nominal_point(m) == std::vector<mpq_class>{mpq_class(23, 200), mpq_class(1, 100)});
}

TEST_CASE("set_parameter_values gives the model written with the substituted literals", "[parameters]") {
  Model m = read(model_text(kParams, kObs, kAct));
  set_parameter_values(m, {mpq_class(1, 5), mpq_class(1, 10)});
  check_probabilities_at_point(m);
  // By hand: misread = 0.2, p_slip = 0.1.
  const Model literal = read(
      "format: mrsc/1\nrobots: 1\nworld:\n  states:\n    S0:\n      observe: {x: 0.2, y: 0.8}\n      act: {a: {T: 0.8865, fail: 0.1135}}\n"
      "task: {start: S0, terminal: [T], edges: [[S0, T]]}\ncontroller:\n  act:\n    - \"Act(x, *, {}, a) = 0.95\"\n");
  check_same_values(m, literal);
  CHECK(current_point(m)[0] == mpq_class(1, 5));
}

TEST_CASE("the writer keeps parameters and expressions, and reads back to the same model", "[parameters]") {
  Model m = read(model_text(kParams, kObs, kAct));
  apply_parameter_settings(m, {{"p_slip", mpq_class(1, 50)}});
  const std::string text = write_model_yaml(m);
  CHECK_THAT(text, Catch::Contains("misread: {value: 0.115, range: [0.05, 0.2]}") && Catch::Contains("p_slip: 0.02") &&
                       Catch::Contains("\"0.985 * (1 - p_slip)\"") && Catch::Contains("= 1 - p_slip / 2"));
  const Model back = read(text);
  check_same_values(m, back);
  CHECK(back.controller->act[0].p.expression()->text() == "1 - p_slip / 2");
}

TEST_CASE("parameter errors name the file, the line and the parameter", "[parameters]") {
  SECTION("an undeclared name") {
    CHECK_THAT(error_of(model_text(kParams, "\"1 - mis_read\"", kAct)),
               Catch::Contains("m.yaml:9:") && Catch::Contains("'mis_read' is not a declared parameter") && Catch::Contains("declared: misread, p_slip"));
  }
  SECTION("a probability that leaves [0, 1] over the declared range, with the point") {
    CHECK_THAT(error_of(model_text(kParams, "\"11 * misread - 1.15\"", "{T: 1}")),
               Catch::Contains("m.yaml:9:") && Catch::Contains("O(S0, x) = ") && Catch::Contains("at misread=") && Catch::Contains("outside [0, 1]"));
  }
  SECTION("outcomes that do not sum to 1 everywhere in the range") {
    const std::string params = "  misread: {value: 0.115, range: [0.05, 0.2]}\n  p_slip: {value: 0.01, range: [0, 0.1]}\n";
    CHECK_THAT(error_of(model_text(params, kObs, "{T: \"1 - p_slip\", fail: \"0.01\"}")),
               Catch::Contains("the outcome probabilities of action a in state 'S0' sum to") && Catch::Contains("at p_slip="));
  }
  SECTION("observations above 1 somewhere in the range") {
    CHECK_THAT(error_of(model_text(kParams, "\"misread * misread / 0.115\"", "{T: 1}")),
               Catch::Contains("the observation probabilities of state 'S0' sum to") && Catch::Contains("at misread=0.2") && Catch::Contains("more than 1"));
  }
  SECTION("a nominal value outside its range") {
    CHECK_THAT(error_of(model_text("  misread: {value: 0.3, range: [0.05, 0.2]}\n  p_slip: 0.01\n", kObs, kAct)),
               Catch::Contains("parameters.misread.value 0.3 lies outside its range [0.05, 0.2]"));
  }
  SECTION("a bad parameter name") {
    CHECK_THAT(error_of(model_text("  2x: 0.1\n", kObs, kAct)), Catch::Contains("parameter name '2x'"));
  }
}

TEST_CASE("identities over the range are proved, not refused", "[parameters]") {
  // 1 - misread + misread is 1 everywhere although interval arithmetic alone cannot show it.
  const std::string params = "  misread: {value: 0.115, range: [0, 1]}\n  p_slip: {value: 0.01, range: [0, 1]}\n";
  std::vector<Diagnostic> warnings = read_model_string(model_text(params, kObs, kAct), "m.yaml").warnings;
  for (const auto& w : warnings) CHECK_THAT(w.message, !Catch::Contains("could not be proved"));
}

TEST_CASE("parameter settings check names and ranges", "[parameters]") {
  Model m = read(model_text(kParams, kObs, kAct));
  CHECK_THROWS_WITH(apply_parameter_settings(m, {{"misreed", mpq_class(1, 10)}}),
                    Catch::Contains("no parameter 'misreed'") && Catch::Contains("declared: misread, p_slip"));
  CHECK_THROWS_WITH(apply_parameter_settings(m, {{"misread", mpq_class(3, 10)}}), Catch::Contains("outside the range [0.05, 0.2]"));
  // Unranged: any value, but the probabilities must stay in [0, 1] at the point.
  CHECK_THROWS_WITH(apply_parameter_settings(m, {{"p_slip", mpq_class(3)}}), Catch::Contains("outside [0, 1]") && Catch::Contains("p_slip=3"));
  // The same name twice: refused, naming both values (the last would otherwise silently win), and
  // the model is left as it was.
  const mpq_class before = m.parameters[0].value;
  CHECK_THROWS_WITH(apply_parameter_settings(m, {{"misread", mpq_class(1, 10)}, {"p_slip", mpq_class(1, 50)}, {"misread", mpq_class(3, 20)}}),
                    Catch::Contains("--param misread is given twice (misread=0.1 and misread=0.15)"));
  CHECK(m.parameters[0].value == before);
  CHECK_NOTHROW(apply_parameter_settings(m, {{"misread", mpq_class(1, 10)}, {"p_slip", mpq_class(1, 50)}}));
}
