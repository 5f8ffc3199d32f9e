// `mrsc synth` as a user runs it: every method and the gradient optimizer on an example, the written
// model read back and checked by `mrsc check`, --json, and invalid options (exit 2).
#include "synth/CliRun.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace mrsc::test;

TEST_CASE("smoke: mrsc synth runs every method on an aliasing example and writes a model mrsc check reads", "[cli][synth][smoke]") {
  // The sweep over every example file is in cli_slow_test.cpp (label slow).
  every_method(example("aliasing/stateless.yaml"), "");
}

TEST_CASE("mrsc synth --json prints the controller, the decisions, the analysis and the findings", "[cli][synth]") {
  const Run r = run_mrsc("synth --json " + example("construction/task1-world.yaml") + " --method dact-nois-nocomm");
  CHECK(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* k : {"model", "method", "robots", "evaluator", "class", "controller", "table", "decisions", "evaluations",
                        "evaluation_seconds", "seconds", "analysis", "findings", "finding_counts", "output"})
    CHECK(j.contains(k));
  CHECK(j["class"] == "DAct-NoIS-NoComm");
  CHECK(j["table"].size() == 10);
  CHECK(j["table"][0] == "Act(<FLUSH R B>, *, {}, <G RIGHT FLUSH R B>) = 1");
  CHECK(j["decisions"][0]["kind"] == "baseline");
  CHECK(j["analysis"]["p_success"].get<double>() > 0);
  CHECK(j["output"].is_null());
}

TEST_CASE("mrsc synth writes the input's world, task and robots with the controller", "[cli][synth]") {
  const std::string out = temp_file("is.yaml");
  const Run r = run_mrsc("synth " + example("construction/task1-world.yaml") + " --method dact-is-nocomm --robots 1 --noise-floor 0.06 -o " + out);
  CHECK(r.code == 0);
  {
    // The header says how to rerun it: every option given, but not where the output went.
    std::ifstream f(out);
    std::string first;
    std::getline(f, first);
    CHECK(first.find("task1-world.yaml --method dact-is-nocomm --robots 1 --noise-floor 0.06`") != std::string::npos);
    CHECK(first.find(" -o") == std::string::npos);
  }
  const Run a = run_mrsc("analyze --json " + out + " --robots 1");
  REQUIRE(a.code == 0);
  const nlohmann::json j = nlohmann::json::parse(a.out);
  CHECK(j["p_success"].get<double>() > 0.1);
  const Run check = run_mrsc("check --json " + out);
  const nlohmann::json c = nlohmann::json::parse(check.out);
  CHECK(c["robots"] == 8);  // the file keeps its own number of robots
  CHECK(c["class"] == "DAct-IS-NoComm");
  std::filesystem::remove(out);
}

TEST_CASE("mrsc synth rejects invalid options with exit 2", "[cli][synth]") {
  const std::string f = example("aliasing/stateless.yaml");
  for (const char* bad : {"--method nonsense", "--method pact-nois-nocomm --elite 80 --mutation 40", "--method dact-nois-nocomm --alpha 2",
                          "--method pact-nois-nocomm --optimizer gradient --evaluator mc", "--method pact-nois-nocomm --objective within",
                          "--method dact-is-nocomm --objective within --horizon 5", "--method dact-nois-comm --coloring purple",
                          "--method dact-nois-nocomm --robots 0", "--method pact-nois-nocomm --digits 9",
                          "--method dact-is-nocomm --noise-floor often", "--method dact-nois-comm --noise-floor 1",
                          "--method dact-nois-comm --noise-floor 0.1x", "--method dact-nois-comm --noise-floor -0.1"}) {
    INFO(bad);
    CHECK(run_mrsc(std::string("synth ") + f + " " + bad).code == 2);
  }
  CHECK(run_mrsc("synth " + example("nonexistent.yaml") + " --method dact-nois-nocomm").code == 2);
}

TEST_CASE("mrsc synth chooses the noise floor by default and reports it in the text and in --json", "[cli][synth][noise-floor]") {
  const std::string args = "synth " + example("construction/task1-world.yaml") + " --method dact-nois-comm --robots 3";
  const Run j = run_mrsc(args + " --json");
  REQUIRE(j.code == 0);
  const nlohmann::json o = nlohmann::json::parse(j.out);
  REQUIRE(o["noise_floor"].is_object());
  CHECK(o["noise_floor"]["mode"] == "auto");
  CHECK(o["noise_floor"]["chosen"].get<double>() > 0);
  CHECK(o["noise_floor"]["candidates"].size() == 27);  // 0 and Task 1's 26 distinct O(s, x)
  int chosen = 0;
  double best = 0;
  for (const auto& c : o["noise_floor"]["candidates"]) {
    chosen += c["chosen"].get<bool>() ? 1 : 0;
    if (c["chosen"].get<bool>()) best = c["p_success"].get<double>();
  }
  CHECK(chosen == 1);
  for (const auto& c : o["noise_floor"]["candidates"]) CHECK(c["p_success"].get<double>() <= best);
  CHECK(o["analysis"]["p_success"].get<double>() == Approx(best).epsilon(1e-9));
  CHECK(o["decisions"].back()["kind"] == "noise-floor");
  const Run t = run_mrsc(args);
  CHECK(t.code == 0);
  CHECK(t.out.find("noise floor: auto, chose ") != std::string::npos);
  CHECK(t.out.find("[noise-floor]") != std::string::npos);
  // A number is used as given.
  const nlohmann::json given = nlohmann::json::parse(run_mrsc(args + " --noise-floor 0.06 --json").out);
  CHECK(given["noise_floor"]["mode"] == "given");
  CHECK(given["noise_floor"]["chosen"].get<double>() == 0.06);
  const nlohmann::json explicit_auto = nlohmann::json::parse(run_mrsc(args + " --noise-floor auto --json").out);
  CHECK(explicit_auto["noise_floor"]["mode"] == "auto");
  CHECK(explicit_auto["noise_floor"]["chosen"] == o["noise_floor"]["chosen"]);  // deterministic
}

// The real check behind the smoke test every_method (CliRun.hpp): for every method, the file synth
// writes holds the rules synth reports, is the controller synth evaluated (analyze on the file gives
// synth's P(success)), and check on the file finds what synth reported.
TEST_CASE("the model synth writes is the controller it reports, and synth's findings are check's findings", "[cli][synth]") {
  const std::string f = example("aliasing/stateless.yaml");
  for (const auto& m : kMethods) {
    INFO(m);
    const std::string out = temp_file("real.yaml");
    const Run r = run_mrsc("synth --json " + f + " " + m + " -o " + out);
    REQUIRE((r.code == 0 || r.code == 1));
    const nlohmann::json j = nlohmann::json::parse(r.out);
    // The rules in the file, in order: the quoted Act/IState/Comm entries.
    std::vector<std::string> written;
    {
      std::ifstream in(out);
      for (std::string line; std::getline(in, line);) {
        const auto q = line.find('"');
        if (q == std::string::npos) continue;
        const auto e = line.find('"', q + 1);
        const std::string rule = line.substr(q + 1, e - q - 1);
        if (rule.rfind("Act(", 0) == 0 || rule.rfind("IState(", 0) == 0 || rule.rfind("Comm(", 0) == 0) written.push_back(rule);
      }
    }
    std::vector<std::string> reported = j["table"].get<std::vector<std::string>>();
    std::sort(written.begin(), written.end());
    std::sort(reported.begin(), reported.end());
    CHECK(written == reported);
    CHECK_FALSE(written.empty());
    const Run a = run_mrsc("analyze --json " + out);
    REQUIRE(a.code == 0);
    CHECK(nlohmann::json::parse(a.out)["p_success"].get<double>() == Approx(j["analysis"]["p_success"].get<double>()).margin(1e-12));
    const Run c = run_mrsc("check --json " + out);
    CHECK(c.code == r.code);
    const nlohmann::json cj = nlohmann::json::parse(c.out);
    CHECK(cj["finding_counts"] == j["finding_counts"]);
    CHECK(cj["findings"].size() == j["findings"].size());
    std::filesystem::remove(out);
  }
}
