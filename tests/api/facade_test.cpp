// The facade (mrsc/mrsc.hpp) against the command: to_json of each report equals `mrsc ... --json`
// apart from the timings, errors are the typed exceptions with file:line, and parameters edit the model.
#include "ApiTestHelpers.hpp"
#include "support/RunMrsc.hpp"

#include <mrsc/api/Json.hpp>
#include <mrsc/mrsc.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using mrsc::test::example;
using mrsc::test::read_text;
using mrsc::test::source;
using mrsc::test::run_mrsc;

namespace {

// The timings are the only fields that differ between two runs of the same analysis.
nlohmann::json without_timings(nlohmann::json j) {
  j.erase("build_seconds");
  j.erase("solve_seconds");
  return j;
}

nlohmann::json cli_json(const std::string& args) {
  const auto run = run_mrsc(args);
  REQUIRE(run.code <= 1);
  return nlohmann::json::parse(run.out);
}

}  // namespace

TEST_CASE("facade analyze equals mrsc analyze --json, in doubles and exactly") {
  const std::string file = "examples/aliasing/internal-state.yaml";
  const mrsc::LoadedModel model = mrsc::load_model(source(file));
  for (const std::string solver : {"topological", "rational"}) {
    mrsc::AnalyzeRequest r;
    r.solver = solver;
    r.robots = 3;
    r.explain = true;
    r.horizon = 5;
    nlohmann::json lib = without_timings(mrsc::analyze_json(mrsc::analyze(model, r)));
    nlohmann::json cli = without_timings(cli_json("analyze " + example("aliasing/internal-state.yaml") + " --robots 3 --explain --horizon 5 --json --solver " + solver));
    lib["model"] = cli["model"];  // the path as given: absolute for the command here
    CHECK(lib == cli);
  }
}

TEST_CASE("facade check and simulate equal the command's --json") {
  const mrsc::LoadedModel model = mrsc::load_model(source("examples/checks/leaky-guard.yaml"));
  nlohmann::json check = mrsc::check_json(mrsc::check(model));
  check["model"] = "x";
  nlohmann::json cli = cli_json("check " + example("checks/leaky-guard.yaml") + " --json");
  cli["model"] = "x";
  CHECK(check == cli);

  const mrsc::LoadedModel sim_model = mrsc::load_model(source("examples/aliasing/stateless.yaml"));
  mrsc::SimulateRequest s;
  s.options.trials = 2000;
  s.options.seed = 7;
  s.options.threads = 2;
  nlohmann::json sim = nlohmann::json::parse(mrsc::to_json(mrsc::simulate(sim_model, s)));
  nlohmann::json sim_cli = cli_json("simulate " + example("aliasing/stateless.yaml") + " --trials 2000 --seed 7 --threads 2 --json");
  sim["model"] = sim_cli["model"];
  CHECK(sim == sim_cli);
}

TEST_CASE("facade crosscheck, export and synthesize equal the command's --json") {
  const mrsc::LoadedModel model = mrsc::load_model(source("examples/aliasing/internal-state.yaml"));
  mrsc::CrosscheckRequest c;
  c.simulation.trials = 3000;
  c.simulation.seed = 5;
  c.simulation.threads = 2;
  nlohmann::json cross = nlohmann::json::parse(mrsc::to_json(mrsc::crosscheck(model, c)));
  nlohmann::json cross_cli = cli_json("crosscheck " + example("aliasing/internal-state.yaml") + " --trials 3000 --seed 5 --threads 2 --json");
  cross["model"] = cross_cli["model"];
  CHECK(cross == cross_cli);

  const std::string dir = std::filesystem::temp_directory_path() / ("mrsc-api-export-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  mrsc::ExportRequest e;
  e.prism = dir + "/lib";
  e.mid_round = true;
  const mrsc::ExportReport exported = mrsc::export_model(model, e);
  nlohmann::json ex = nlohmann::json::parse(mrsc::to_json(exported));
  nlohmann::json ex_cli = cli_json("export " + example("aliasing/internal-state.yaml") + " --mid-round --json --prism " + mrsc::test::quote(dir + "/cli"));
  CHECK(read_text(dir + "/lib.tra") == read_text(dir + "/cli.tra"));
  ex["model"] = ex_cli["model"];
  for (auto& f : ex["files"]) f["path"] = "";
  for (auto& f : ex_cli["files"]) f["path"] = "";
  CHECK(ex == ex_cli);
  std::filesystem::remove_all(dir);

  const mrsc::LoadedModel world = mrsc::load_model(source("examples/construction/task1-world.yaml"));
  mrsc::SynthesizeRequest s;
  s.method = "dact-nois-nocomm";
  s.robots = 2;
  nlohmann::json syn = mrsc::synthesize_json(mrsc::synthesize(world, s));
  nlohmann::json syn_cli = cli_json("synth " + example("construction/task1-world.yaml") + " --method dact-nois-nocomm --robots 2 --json");
  for (auto* j : {&syn, &syn_cli}) {
    (*j)["model"] = "";
    j->erase("seconds");
    j->erase("evaluation_seconds");
  }
  CHECK(syn == syn_cli);
}

TEST_CASE("facade errors are InputError with file:line:column") {
  try {
    (void)mrsc::load_model_text("format: mrsc/1\nname: x\nrobots: zz\n", "bad.yaml");
    FAIL("no error");
  } catch (const mrsc::InputError& e) {
    CHECK(e.loc().file == "bad.yaml");
    CHECK(e.loc().line == 3);
    CHECK(std::string(e.what()).rfind("bad.yaml:3:", 0) == 0);
  }
  mrsc::LoadedModel m = mrsc::load_model(source("examples/aliasing/stateless.yaml"));
  CHECK_THROWS_AS(mrsc::set_robots(m, 0), mrsc::InputError);
  CHECK_THROWS_AS(mrsc::set_parameter(m, "act[99]", "0.5"), mrsc::InputError);
  CHECK_THROWS_AS(mrsc::set_parameter(m, "O(nowhere, <x>)", "0.5"), mrsc::InputError);
  CHECK_THROWS_AS(mrsc::set_parameter(m, "act[1]", "1.5"), mrsc::InputError);
  mrsc::AnalyzeRequest r;
  r.solver = "no-such-solver";
  CHECK_THROWS_AS(mrsc::analyze(m, r), mrsc::InputError);
}

TEST_CASE("set_parameter gives the analysis of the file edited the same way") {
  const std::string text = read_text(source("examples/aliasing/stateless.yaml"));
  mrsc::LoadedModel m = mrsc::load_model_text(text, "m.yaml");
  const std::vector<std::string> names = mrsc::parameter_names(m);
  REQUIRE(!names.empty());
  // The first Act rule, by its text and by its number, at 1/3: the same as writing "= 1/3" in the file.
  const auto& rule = m.model.controller->act.front();
  const std::string p_text = rule.p.text();
  mrsc::LoadedModel by_name = m, by_index = m;
  std::string rule_name;
  for (const auto& n : names)
    if (n.rfind("Act(", 0) == 0) {
      rule_name = n;
      break;
    }
  REQUIRE(!rule_name.empty());
  mrsc::set_parameter(by_name, rule_name, "1/3");
  mrsc::set_parameter(by_index, "act[1]", "1/3");
  std::string edited = text;
  const std::size_t at = edited.find(rule_name.substr(4, 6));  // the rule's line in the file
  REQUIRE(at != std::string::npos);
  const std::size_t eq = edited.find("= " + p_text, at);
  REQUIRE(eq != std::string::npos);
  edited.replace(eq, 2 + p_text.size(), "= 1/3");
  mrsc::AnalyzeRequest r;
  r.solver = "rational";
  const auto want = mrsc::analyze(mrsc::load_model_text(edited, "m.yaml"), r).result.p_success.exact;
  CHECK(mrsc::analyze(by_name, r).result.p_success.exact == want);
  CHECK(mrsc::analyze(by_index, r).result.p_success.exact == want);
  CHECK(mrsc::analyze(m, r).result.p_success.exact != want);
}

TEST_CASE("docs/library.md shows the example that is built and run") {
  const std::string page = read_text(source("docs/library.md"));
  std::string code = read_text(source("tests/api/library_example.cpp"));
  code = code.substr(code.find("#include <mrsc/mrsc.hpp>"));  // the page leaves out the two-line header
  CHECK(page.find(code) != std::string::npos);
}
