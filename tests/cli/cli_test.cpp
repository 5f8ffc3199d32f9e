// The mrsc command as a whole: usage errors, --help and --version, and the exit-code contract of
// the README (0 ok, 1 a finding, 2 invalid input, 3 could not finish), never a crash.
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>

#include <unistd.h>

using mrsc::test::example;
using mrsc::test::quote;
using mrsc::test::run_mrsc;
using mrsc::test::slurp;

TEST_CASE("without a subcommand mrsc prints its usage and exits 2", "[cli]") {
  auto r = run_mrsc("");
  CHECK(r.code == 2);
  CHECK_THAT(r.err + r.out, Catch::Contains("subcommand"));
}

TEST_CASE("the main help lists every subcommand and --version names the program", "[cli]") {
  auto h = run_mrsc("--help");
  CHECK(h.code == 0);
  for (const char* c : {"check", "simulate", "analyze", "crosscheck", "export", "color", "synth", "construction"})
    CHECK_THAT(h.out, Catch::Contains(c));
  auto v = run_mrsc("--version");
  CHECK(v.code == 0);
  CHECK_THAT(v.out, Catch::Contains("mrsc"));
}

TEST_CASE("an unknown subcommand or option is a usage error, exit 2", "[cli]") {
  CHECK(run_mrsc("frobnicate").code == 2);
  CHECK(run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --no-such-option").code == 2);
  auto r = run_mrsc("analyze " + example("aliasing/stateless.yaml") + " --solver magic");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("topological, lu, iterative, rational"));
}

TEST_CASE("invalid input names file:line:column and exits 2, with nothing on stdout", "[cli]") {
  auto dir = std::filesystem::temp_directory_path() / "mrsc-cli-test";
  std::filesystem::create_directories(dir);
  auto bad = dir / "bad.yaml";
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("format: mrsc/1\nrobots: 2\nworld:\n  states:\n    S0:\n      observe: {\"<x>\": 1.5}\ntask:\n  start: S0\n  terminal: [T]\n  edges: [[S0, T]]\n", f);
    std::fclose(f);
  }
  for (const char* cmd : {"check", "analyze", "simulate", "crosscheck", "export"}) {
    INFO(cmd);
    auto r = run_mrsc(std::string(cmd) + " " + quote(bad.string()) + (std::string(cmd) == "export" ? " --prism /tmp/x" : ""));
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("bad.yaml:6:24: error: O(S0, <x>) must be a probability in [0, 1], got 1.5"));
    CHECK(r.out.empty());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a chain beyond --max-states stops analyze with exit 3 and the numbers", "[cli]") {
  auto r = run_mrsc("analyze " + example("aliasing/internal-state.yaml") + " --robots 20 --max-states 5");
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Catch::Contains("more than --max-states 5 states"));
  CHECK(r.out.empty());
}

TEST_CASE("analyze --json is one object with the documented fields, exact fractions with --solver rational", "[cli]") {
  auto r = run_mrsc("analyze " + example("aliasing/internal-state.yaml") + " --robots 3 --solver rational --horizon 10 --json");
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"robots", "p_success", "p_failure", "p_stuck", "terminal", "reach", "expected_rounds", "expected_rounds_success",
                        "states", "transitions", "solver", "residual", "build_seconds", "solve_seconds", "horizon"})
    CHECK(j.contains(k));
  CHECK(j["p_success_exact"] == "3/7");
  CHECK(j["p_failure_exact"] == "4/7");
  CHECK(j["p_stuck_exact"] == "0");
  CHECK(j["robots"] == 3);
  auto stuck = nlohmann::json::parse(run_mrsc("analyze " + example("aliasing/communication.yaml") + " --robots 1 --json").out);
  CHECK(stuck["expected_rounds"].is_null());
  CHECK(stuck["p_stuck"] == 1.0);
}

TEST_CASE("analyze lumps internal states that act alike, and --no-lumping gives the same exact numbers on a bigger chain", "[cli]") {
  const std::string f = example("tracker/tracker8.yaml") + " --robots 6 --solver rational --json";
  auto lumped = run_mrsc("analyze " + f), plain = run_mrsc("analyze " + f + " --no-lumping");
  REQUIRE(lumped.code == 0);
  REQUIRE(plain.code == 0);
  auto a = nlohmann::json::parse(lumped.out), b = nlohmann::json::parse(plain.out);
  CHECK(a["lumped"] == true);
  CHECK(b["lumped"] == false);
  CHECK(a["states"].get<int>() < b["states"].get<int>());
  for (const char* k : {"p_success_exact", "p_failure_exact", "expected_rounds_exact", "reach_exact"}) CHECK(a[k] == b[k]);
  CHECK(a["p_success_exact"] == "43046721/100000000");  // 0.9^8: each stage decided by its first act
  auto text = run_mrsc("analyze " + example("tracker/tracker8.yaml") + " --robots 6");
  CHECK_THAT(text.out, Catch::Contains("counted together; --no-lumping"));
}

TEST_CASE("analyze --threads builds the same chain and prints the same numbers for any number of threads", "[cli]") {
  const std::string f = example("construction/task1-dact-is-nocomm.yaml") + " --robots 6 --json";
  // The multi-foraging chain (11 210 states) is long enough to be shared by the threads, and its act
  // types carry roles (a run-dependent last bit of reach until 2026-12-17).
  for (const std::string& model : {f, example("foraging/dact-nois-nocomm.yaml") + " --json"}) {
    INFO(model);
    auto one = run_mrsc("analyze " + model + " --threads 1"), two = run_mrsc("analyze " + model + " --threads 2");
    REQUIRE(one.code == 0);
    REQUIRE(two.code == 0);
    auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
    for (auto* j : {&a, &b}) {
      j->erase("build_seconds");
      j->erase("solve_seconds");
    }
    CHECK(a == b);
  }
  CHECK(run_mrsc("analyze " + f + " --threads -1").code == 2);
  CHECK_THAT(run_mrsc("analyze --help").out, Catch::Contains("--threads"));
}

TEST_CASE("export --threads writes the same files, byte for byte, for any number of threads", "[cli]") {
  const auto dir = std::filesystem::temp_directory_path() / ("mrsc-cli-export-threads-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string model = example("foraging/dact-nois-nocomm.yaml");
  for (const char* t : {"1", "2"})
    REQUIRE(run_mrsc("export " + model + " --threads " + t + " --prism " + quote((dir / t).string())).code == 0);
  for (const char* ext : {".tra", ".lab", ".sta"}) {
    INFO(ext);
    const std::string one = slurp(dir / (std::string("1") + ext));
    CHECK(one.size() > 1000);
    CHECK(one == slurp(dir / (std::string("2") + ext)));
  }
  CHECK(run_mrsc("export " + model + " --threads -1 --prism " + quote((dir / "x").string())).code == 2);
  CHECK_THAT(run_mrsc("export --help").out, Catch::Contains("--threads"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("sweep --threads prints the same table and JSON for any number of threads", "[cli]") {
  // Task 1 at 10 robots: chains of 18 744 states, long enough for the build to share its batches.
  const std::string run = "sweep " + example("construction/task1-dact-is-nocomm.yaml") + " --param misread_flush=0.092:0.138:2 --robots 10";
  for (const char* form : {"", " --json"}) {
    INFO(form);
    const auto one = run_mrsc(run + " --threads 1" + form), two = run_mrsc(run + " --threads 2" + form);
    REQUIRE(one.code == 0);
    CHECK(two.code == 0);
    CHECK(one.out == two.out);
  }
  CHECK(run_mrsc(run + " --threads -1").code == 2);
  CHECK_THAT(run_mrsc("sweep --help").out, Catch::Contains("--threads"));
}

TEST_CASE("crosscheck exits 0 when the methods agree and 1 when an interval misses", "[cli]") {
  CHECK(run_mrsc("crosscheck " + example("aliasing/internal-state.yaml") + " --robots 3 --trials 20000 --quiet").code == 0);
  // A 1% interval of a million trials is far narrower than the estimate's error: it misses.
  auto r = run_mrsc("crosscheck " + example("aliasing/internal-state.yaml") + " --robots 3 --trials 1000000 --confidence 0.01 --quiet --json");
  CHECK(r.code == 1);
  CHECK(nlohmann::json::parse(r.out)["agree"] == false);
}

TEST_CASE("mrsc check /dev/zero stops at the input limit with exit 2, quickly (issue 12, defect 6)", "[cli][input]") {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_mrsc("check /dev/zero");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::StartsWith("/dev/zero: error: the file is larger than the input limit of 64 MiB (--max-input-bytes raises it)"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10.0);
}

// The real check behind the examples smoke test's simulate runs (tests/cli/examples_test.cpp): the
// estimate of `simulate --json` against a value derived by hand. examples/aliasing/stateless.yaml:
// in S0 a robot sees <y> or <x> (1/2 each) and acts <a> (S0 -> S1) or <b>, which S0 does not list
// (unlisted: fail). One robot: failure at once with 1/2; otherwise in S1 it sees <x> (1/2: <b>,
// S1 -> S2, success) or <z> (no rule: nothing) until <x> comes, so P(success) = 1/2. Two robots:
// both <y>: the second <a> is applied in S1, which does not list it: failure; both <x>: failure;
// one of each (1/2): success exactly when <a> goes first (1/2), so P(success) = 1/4 in one round.
TEST_CASE("simulate --json estimates the hand-derived P(success) of the stateless aliasing example", "[cli][simulate]") {
  for (const auto& [robots, exact] : {std::pair{1, 0.5}, std::pair{2, 0.25}}) {
    INFO(robots << " robots");
    auto r = run_mrsc("simulate " + example("aliasing/stateless.yaml") + " --robots " + std::to_string(robots) +
                      " --trials 20000 --seed 11 --quiet --json");
    REQUIRE(r.code == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["timeouts"] == 0);
    // 20 000 trials: a standard deviation of at most 0.0036; 0.015 is more than 4 of them.
    CHECK(j["p_success"]["estimate"].get<double>() == Approx(exact).margin(0.015));
    CHECK(j["p_failure"]["estimate"].get<double>() == Approx(1 - exact).margin(0.015));
  }
}

TEST_CASE("analyze --param NAME=LOW:HIGH bounds P(success) and E[rounds] over the box; the extreme points' own analyses lie in the bounds", "[cli][bounds]") {
  auto dir = std::filesystem::temp_directory_path() / "mrsc-cli-bounds-test";
  std::filesystem::create_directories(dir);
  const auto model = (dir / "m.yaml").string();
  {
    std::FILE* f = std::fopen(model.c_str(), "w");
    std::fputs("format: mrsc/1\nrobots: 2\nparameters:\n  misread: {value: 0.115, range: [0.05, 0.2]}\n  p_slip: 0.01\n"
               "world:\n  states:\n    S0:\n      observe: {x: \"1 - misread\", y: misread}\n"
               "      act: {a: {T: \"0.985 * (1 - p_slip)\", fail: \"1 - 0.985 * (1 - p_slip)\"}}\n"
               "task: {start: S0, terminal: [T], edges: [[S0, T]]}\n"
               "controller:\n  act:\n    - \"Act(x, *, {}, a) = 0.5\"\n",
               f);
    std::fclose(f);
  }
  const auto r = run_mrsc("analyze " + quote(model) + " --param misread=0.08:0.15 --param p_slip=0:0.05 --bound-gap 1e-4 --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& b = j.at("p_success_bounds");
  const double low = b.at("low"), high = b.at("high"), gap = b.at("gap");
  CHECK(low <= high);
  CHECK(b.at("gap_reached") == true);
  CHECK(gap <= 1e-4);
  CHECK(j.at("p_failure_bounds").at("low").get<double>() <= j.at("p_failure_bounds").at("high").get<double>());
  // The worst point, analysed on its own with --param NAME=VALUE, gives the value in [low, low + gap].
  auto analysis_at = [&](const nlohmann::json& point) {
    char args[256];
    std::snprintf(args, sizeof args, " --param misread=%.17g --param p_slip=%.17g --json", point.at("misread").get<double>(),
                  point.at("p_slip").get<double>());
    const auto one = run_mrsc("analyze " + quote(model) + args);
    REQUIRE(one.code == 0);
    return nlohmann::json::parse(one.out);
  };
  auto at = [&](const nlohmann::json& point) { return analysis_at(point).at("p_success").get<double>(); };
  const double worst = at(b.at("worst"));
  CHECK(worst >= low - 1e-12);
  CHECK(worst <= low + 1e-4 + 1e-12);
  CHECK(at(b.at("best")) <= high + 1e-12);
  // Every point of the box lies within the bounds (a few, spread over it).
  for (const auto& [m, s] : std::vector<std::pair<double, double>>{{0.08, 0}, {0.15, 0.05}, {0.1, 0.02}, {0.13, 0.04}}) {
    const double v = at(nlohmann::json{{"misread", m}, {"p_slip", s}});
    CHECK(v >= low - 1e-12);
    CHECK(v <= high + 1e-12);
  }
  // E[rounds]: finite bounds (nothing gets stuck here) that contain each point's own expected_rounds,
  // the extremes found among them, refined to --rounds-gap (default 1e-2) relative.
  const auto& e = j.at("expected_rounds_bounds");
  REQUIRE(e.at("high").is_number());
  const double elow = e.at("low"), ehigh = e.at("high");
  CHECK(elow <= ehigh);
  CHECK(e.at("gap_reached") == true);
  CHECK(e.at("gap").get<double>() <= 1e-2);
  for (const char* side : {"lowest", "highest"}) {
    const double v = analysis_at(e.at(side)).at("expected_rounds");
    CHECK(v == Approx(e.at(std::string(side) + "_expected_rounds").get<double>()).epsilon(1e-12));
    CHECK(v >= elow * (1 - 1e-12));
    CHECK(v <= ehigh * (1 + 1e-12));
  }
  for (const auto& [m, s] : std::vector<std::pair<double, double>>{{0.08, 0}, {0.15, 0.05}, {0.1, 0.02}}) {
    const double v = analysis_at(nlohmann::json{{"misread", m}, {"p_slip", s}}).at("expected_rounds");
    CHECK(v >= elow * (1 - 1e-12));
    CHECK(v <= ehigh * (1 + 1e-12));
  }
  // A model that can get stuck (S1 sees only <z>, for which no rule fires): E[rounds] is infinite at
  // every point of the box, so both bounds are null.
  const auto stuck_model = (dir / "stuck.yaml").string();
  {
    std::FILE* f = std::fopen(stuck_model.c_str(), "w");
    std::fputs("format: mrsc/1\nrobots: 1\nparameters:\n  misread: {value: 0.1, range: [0.05, 0.2]}\n"
               "world:\n  states:\n    S0:\n      observe: {x: 1}\n      act: {a: {T: \"1 - misread\", S1: misread}}\n"
               "    S1:\n      observe: {z: 1}\n"
               "task: {start: S0, terminal: [T], edges: [[S0, T], [S0, S1], [S1, T]]}\n"
               "controller:\n  act:\n    - \"Act(x, *, {}, a) = 0.5\"\n",
               f);
    std::fclose(f);
  }
  const auto stuck = run_mrsc("analyze " + quote(stuck_model) + " --param misread=0.08:0.15 --json");
  INFO(stuck.err);
  REQUIRE(stuck.code == 0);
  const auto sj = nlohmann::json::parse(stuck.out);
  CHECK(sj.at("p_stuck").get<double>() > 0);
  CHECK(sj.at("expected_rounds_bounds").at("low").is_null());
  CHECK(sj.at("expected_rounds_bounds").at("high").is_null());
  CHECK(sj.at("expected_rounds_bounds").at("gap_reached") == true);
  const auto stuck_text = run_mrsc("analyze " + quote(stuck_model) + " --param misread=0.08:0.15");
  CHECK_THAT(stuck_text.out, Catch::Contains("E[rounds]              [infinite, infinite]"));
  auto rounds_gap_alone = run_mrsc("analyze " + quote(model) + " --rounds-gap 0.01");
  CHECK(rounds_gap_alone.code == 2);
  CHECK_THAT(rounds_gap_alone.err, Catch::Contains("--rounds-gap needs a box"));
  // Bad boxes: exit 2 naming the parameter.
  auto unknown = run_mrsc("analyze " + quote(model) + " --param misreed=0.1:0.2");
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("misreed") && Catch::Contains("misread, p_slip"));
  auto outside = run_mrsc("analyze " + quote(model) + " --param misread=0.01:0.1");
  CHECK(outside.code == 2);
  CHECK_THAT(outside.err, Catch::Contains("outside the range [0.05, 0.2]"));
  auto gap_alone = run_mrsc("analyze " + quote(model) + " --bound-gap 0.01");
  CHECK(gap_alone.code == 2);
  CHECK_THAT(gap_alone.err, Catch::Contains("--bound-gap needs a box"));
  // The range as the help gives it, not CLI::Range's "0.000000 to 1.000000".
  auto gap_zero = run_mrsc("analyze " + quote(model) + " --param misread=0.08:0.15 --bound-gap 0");
  CHECK(gap_zero.code == 2);
  CHECK_THAT(gap_zero.err, Catch::Contains("--bound-gap: must be a number from 1e-12 to 1, got '0'"));
  auto interval_elsewhere = run_mrsc("simulate " + quote(model) + " --param misread=0.08:0.15");
  CHECK(interval_elsewhere.code == 2);
  auto help = run_mrsc("analyze --help");
  CHECK_THAT(help.out, Catch::Contains("NAME=LOW:HIGH") && Catch::Contains("--bound-gap") && Catch::Contains("--rounds-gap") &&
                          Catch::Contains("E[rounds]"));
  std::filesystem::remove_all(dir);
}
