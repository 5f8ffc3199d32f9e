// --param NAME=VALUE end to end: the number analyze gives with a parameter set equals the number of a
// copy of the model with the value substituted by hand; errors are exit 2 with the name.
#include "support/RunMrsc.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

#include <unistd.h>

using mrsc::test::example;
using mrsc::test::run_mrsc;

namespace {

// The aliasing example over a parameter: O(S0, <y>) = seen, O(S0, <x>) = 1 - seen; <a> succeeds with
// probability place.
std::string model(const std::string& seen, const std::string& place, bool literal) {
  std::string head = "format: mrsc/1\nrobots: 2\n";
  if (!literal) head += "parameters:\n  seen: {value: 0.5, range: [0.1, 0.9]}\n  place: 1\n";
  return head + "world:\n  unlisted: fail\n  states:\n    S0:\n      observe: {\"<y>\": " + seen + ", \"<x>\": " +
         (literal ? "" : "\"1 - ") + (literal ? "" : "seen\"") + (literal ? std::string() : "") + "}\n" +
         "      act:\n        \"<a>\": {S1: " + place + (literal ? "" : ", fail: \"1 - place\"") + "}\n" +
         "    S1:\n      observe: {\"<x>\": 0.5, \"<z>\": 0.5}\n      act:\n        \"<b>\": {S2: 1}\n"
         "  actions:\n    \"<a>\": {trigger: \"<y>\"}\n    \"<b>\": {trigger: \"<x>\"}\n"
         "task:\n  start: S0\n  terminal: [S2]\n  edges: [[S0, S1], [S1, S2]]\n"
         "controller:\n  act:\n    - \"Act(<y>, *, {}, <a>) = 1\"\n    - \"Act(<x>, *, {}, <b>) = 1\"\n";
}

std::string write(const std::string& name, const std::string& text) {
  // Per process: ctest runs each test case of this file as a process of its own, in parallel, and
  // two of them writing one with.yaml read each other's half-written file.
  auto dir = std::filesystem::temp_directory_path() / ("mrsc-param-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto path = (dir / name).string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

double p_success(const std::string& args) {
  auto r = run_mrsc("analyze " + args + " --solver rational --json");
  INFO(args << "\n" << r.err);
  REQUIRE(r.code == 0);
  return nlohmann::json::parse(r.out)["p_success"].get<double>();
}

}  // namespace

TEST_CASE("option --param gives the numbers of the model with the value written in", "[cli][param]") {
  const std::string with = write("with.yaml", model("seen", "place", false));
  // The literal twin at seen = 0.3, place = 0.8: O(S0, <x>) = 0.7, P(S0, <a>, fail) = 0.2.
  std::string lit = model("0.3", "0.8", true);
  lit.replace(lit.find("\"<x>\": }"), 8, "\"<x>\": 0.7}");
  lit.replace(lit.find("{S1: 0.8}"), 9, "{S1: 0.8, fail: 0.2}");
  const std::string literal = write("literal.yaml", lit);
  const double nominal = p_success(with);
  const double set = p_success(with + " --param seen=0.3 --param place=4/5");
  CHECK(set == p_success(literal));
  CHECK(set != nominal);
  // The nominal point is the file's value.
  CHECK(p_success(with + " --param seen=1/2") == nominal);
}

TEST_CASE("option --param: errors are exit 2 naming the parameter", "[cli][param]") {
  const std::string with = write("with.yaml", model("seen", "place", false));
  auto unknown = run_mrsc("analyze " + with + " --param sen=0.3");
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("parameter sen: no such parameter or probability") &&
                              Catch::Contains("the model declares seen, place") && Catch::Contains("act[K]"));
  auto no_rule = run_mrsc("analyze " + with + " --param act[3]=0.5");
  CHECK(no_rule.code == 2);
  CHECK_THAT(no_rule.err, Catch::Contains("act[3]"));
  auto outside = run_mrsc("check " + with + " --param seen=0.95");
  CHECK(outside.code == 2);
  CHECK_THAT(outside.err, Catch::Contains("seen=0.95 lies outside the range [0.1, 0.9]"));
  auto interval = run_mrsc("simulate " + with + " --param seen=0.1:0.3");
  CHECK(interval.code == 2);
  CHECK_THAT(interval.err, Catch::Contains("intervals are for analyze --param"));
  auto leaves = run_mrsc("analyze " + with + " --param place=2");
  CHECK(leaves.code == 2);
  CHECK_THAT(leaves.err, Catch::Contains("outside [0, 1]") && Catch::Contains("place=2"));
  auto malformed = run_mrsc("analyze " + with + " --param seen");
  CHECK(malformed.code == 2);
}

TEST_CASE("option --param takes a probability by name in every command, as sweep --param and the library do", "[cli][param]") {
  // The literal model with its first Act rule at 1/2 instead of 1, written by hand, against the same
  // model with --param act[1]=1/2, --param 'Act(<y>, *, {}, <a>)=1/2' and O(S0, <y>) set by name.
  const std::string lit = model("0.3", "0.8", true);
  std::string half = lit;
  half.replace(half.find("Act(<y>, *, {}, <a>) = 1"), 24, "Act(<y>, *, {}, <a>) = 1/2");
  std::string fixed = lit;
  fixed.replace(fixed.find("\"<x>\": }"), 8, "\"<x>\": 0.7}");
  fixed.replace(fixed.find("{S1: 0.8}"), 9, "{S1: 0.8, fail: 0.2}");
  half.replace(half.find("\"<x>\": }"), 8, "\"<x>\": 0.7}");
  half.replace(half.find("{S1: 0.8}"), 9, "{S1: 0.8, fail: 0.2}");
  std::string seen = fixed;
  const std::string observed = "{\"<y>\": 0.3, \"<x>\": 0.7}";
  seen.replace(seen.find(observed), observed.size(), "{\"<y>\": 0.6, \"<x>\": 0.4}");
  const std::string base = write("fixed.yaml", fixed);
  const double at_half = p_success(write("half.yaml", half));
  CHECK(at_half != p_success(base));
  CHECK(p_success(base + " --param act[1]=1/2") == at_half);
  CHECK(p_success(base + " --param 'Act(<y>, *, {}, <a>)=0.5'") == at_half);
  CHECK(p_success(base + " --param 'O(S0, <y>)=0.6' --param 'O(S0, <x>)=0.4'") == p_success(write("seen.yaml", seen)));
  // The same rule for every command that reads a model; a name given twice is refused here too.
  CHECK(run_mrsc("check " + base + " --param act[1]=1/2").code == 0);
  CHECK(run_mrsc("simulate " + base + " --param act[1]=1/2 --trials 100").code == 0);
  // Values that leave the model invalid: the state's file:line, and which --param did it.
  const auto broken = run_mrsc("analyze " + base + " --param 'O(S0, <y>)=0.9'");
  CHECK(broken.code == 2);
  CHECK_THAT(broken.err, Catch::StartsWith(base + ":") && Catch::Contains("sum to 1.6") &&
                             Catch::Contains("(with --param O(S0, <y>)=0.9)"));
  const auto twice = run_mrsc("analyze " + base + " --param act[1]=1/2 --param act[1]=0.3");
  CHECK(twice.code == 2);
  CHECK_THAT(twice.err, Catch::Contains("--param act[1] is given twice (act[1]=0.5 and act[1]=0.3)"));
}

TEST_CASE("option --param: a parameter given twice is exit 2 naming it, whatever the forms", "[cli][param]") {
  // The last value silently winning would hide a typo in a script.
  const std::string with = write("with.yaml", model("seen", "place", false));
  for (const std::string& args : {"analyze " + with + " --param seen=1/5 --param seen=0.3", "check " + with + " --param place=1 --param place=0.5",
                                  "simulate " + with + " --param seen=0.3 --param place=1 --param seen=0.3",
                                  "analyze " + with + " --param seen=0.3 --param seen=0.2:0.4",
                                  "analyze " + with + " --param seen=0.2:0.4 --param seen=0.3",
                                  "analyze " + with + " --param seen=0.2:0.3 --param seen=0.2:0.4"}) {
    CAPTURE(args);
    const auto r = run_mrsc(args);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("--param seen is given twice") || Catch::Contains("--param place is given twice"));
  }
}

TEST_CASE("option --param LOW:HIGH: a box a probability leaves [0, 1] in is named at its file:line, as a value is", "[cli][param]") {
  const std::string with = write("with.yaml", model("seen", "place", false));
  // place has no declared range: at 1.5 (a value) and over [0, 1.5] (a box) the outcomes of <a> in S0
  // (place, 1 - place, written on one line) leave [0, 1].
  const auto value = run_mrsc("analyze " + with + " --param place=1.5 --json");
  const auto box = run_mrsc("analyze " + with + " --param place=0:1.5 --json");
  REQUIRE(value.code == 2);
  REQUIRE(box.code == 2);
  const auto v = nlohmann::json::parse(value.out)["error"], b = nlohmann::json::parse(box.out)["error"];
  CHECK(b["file"] == with);
  REQUIRE(b["line"].is_number());
  CHECK(b["line"] == v["line"]);  // the act line of S0, where both outcomes are written
  CHECK(b["line"].get<int>() > 0);
  CHECK_THAT(b["message"].get<std::string>(), Catch::Contains("P(S0, <a>, ") && Catch::Contains("narrow the box"));
  const auto text = run_mrsc("analyze " + with + " --param place=0:1.5");
  CHECK_THAT(text.err, Catch::StartsWith(with + ":" + std::to_string(b["line"].get<int>()) + ":"));
  // A box outside the declared range names the declaration (seen: line 4 of the file).
  const auto declared = run_mrsc("analyze " + with + " --param seen=0:0.5 --json");
  REQUIRE(declared.code == 2);
  const auto d = nlohmann::json::parse(declared.out)["error"];
  CHECK(d["file"] == with);
  CHECK(d["line"] == 4);
  CHECK_THAT(d["message"].get<std::string>(), Catch::Contains("outside the range [0.1, 0.9]"));
}

TEST_CASE("option --param is listed by every command that reads a model, and construction models carry the noise", "[cli][param]") {
  for (const char* c : {"check", "analyze", "simulate", "crosscheck", "export", "query", "synth", "color", "curves"}) {
    auto h = run_mrsc(std::string(c) + " --help");
    INFO(c);
    CHECK_THAT(h.out, Catch::Contains("--param"));
  }
  const std::string ex = example("construction/task1-dact-is-nocomm.yaml");
  const double nominal = p_success(ex + " --robots 1");
  CHECK(p_success(ex + " --robots 1 --param misread_flush=0.115") == nominal);
  CHECK(p_success(ex + " --robots 1 --param misread_flush=0.3") < nominal);  // more misreading, less success
}
