// Every error path of the model reader: the message names file:line:column, the element, what was
// expected. Each case mutates one valid model so that exactly one thing is wrong.
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <string>

using namespace mrsc;

namespace {

const std::string kValid = R"yaml(format: mrsc/1
name: "base"
robots: 2
world:
  unlisted: fail
  states:
    S0:
      observe: {"<y>": 0.5, "<x>": 0.5}
      act:
        "<a>": {S1: 0.9, fail: 0.05, stay: 0.05}
    S1:
      observe: {"<x>": 0.5, "<z>": 0.5}
      act: {"<b>": {S2: 1}}
  actions:
    "<b>": {trigger: "<x>"}
task:
  start: S0
  terminal: [S2]
  edges: [[S0, S1], [S1, S2]]
controller:
  class: DAct-IS-Comm
  initial: m0
  istate:
    - "IState(m0, <z>, m1) = 1"
    - {in: m1, on: "<x>", to: m2, p: 0.5}
  comm:
    - "Comm(<z>, c0) = 1"
    - {on: "<y>", send: c1, p: 1}
  act:
    - "Act(<y>, m0, {}, <a>) = 1"
    - {on: "<x>", in: "*", needs: [c0], do: "<b>", p: 1}
)yaml";

std::string mutate(const std::string& find, const std::string& replace) {
  std::string s = kValid;
  auto pos = s.find(find);
  REQUIRE(pos != std::string::npos);
  s.replace(pos, find.size(), replace);
  return s;
}

struct ErrorCase {
  const char* what;
  const char* find;
  const char* replace;
  const char* message;  // a fragment the message must contain
  int line;             // the line it must name (0: any)
};

const ErrorCase kCases[] = {
    {"wrong format", "format: mrsc/1", "format: mrsc/2", "unknown format 'mrsc/2'; expected 'mrsc/1'", 1},
    {"missing format", "format: mrsc/1\n", "", "missing 'format: mrsc/1'", 0},
    {"unknown top-level key", "name: \"base\"", "nmae: \"base\"", "unknown key 'nmae' in the model", 2},
    {"robots < 1", "robots: 2", "robots: 0", "robots must be between 1 and 1000000, got 0", 3},
    {"robots not a number", "robots: 2", "robots: two", "robots must be a whole number, got 'two'", 3},
    {"robots fractional", "robots: 2", "robots: 2.5", "robots must be a whole number, got '2.5'", 3},
    {"missing robots", "robots: 2\n", "", "missing the required key 'robots'", 0},
    {"duplicate key", "robots: 2", "robots: 2\nrobots: 3", "duplicate key 'robots' in the model", 4},
    {"duplicate state", "    S1:\n      observe: {\"<x>\": 0.5, \"<z>\": 0.5}", "    S0:\n      observe: {\"<x>\": 0.5, \"<z>\": 0.5}",
     "duplicate key 'S0' in world.states", 11},
    {"duplicate observation key", "{\"<y>\": 0.5, \"<x>\": 0.5}", "{\"<y>\": 0.5, \"<y>\": 0.5}", "duplicate key '<y>'", 8},
    {"unlisted policy", "unlisted: fail", "unlisted: off", "world.unlisted must be 'fail' or 'stay', got 'off'", 5},
    {"state named fail", "    S1:\n", "    fail:\n", "'fail' is reserved (an outcome) and cannot name a task state", 11},
    {"state named stay", "terminal: [S2]", "terminal: [stay]", "'stay' is reserved", 18},
    {"probability above 1", "\"<y>\": 0.5,", "\"<y>\": 1.5,", "O(S0, <y>) must be a probability in [0, 1], got 1.5", 8},
    {"negative probability", "\"<y>\": 0.5,", "\"<y>\": -0.1,", "O(S0, <y>) must be a probability in [0, 1], got -0.1", 8},
    {"NaN probability", "\"<y>\": 0.5,", "\"<y>\": .nan,", "O(S0, <y>) must be a probability (a number in [0, 1]", 8},
    {"text probability", "\"<y>\": 0.5,", "\"<y>\": abc,", "got 'abc'", 8},
    {"observation sum above 1", "\"<y>\": 0.5,", "\"<y>\": 0.7,", "the observation probabilities of state 'S0' sum to 1.2, more than 1", 7},
    {"outcome sum not 1", "{S1: 0.9, fail: 0.05, stay: 0.05}", "{S1: 0.9, fail: 0.05}", "the outcome probabilities of action <a> in state 'S0' sum to 0.95, expected 1", 10},
    {"outcome probability bad", "{S1: 0.9, fail: 0.05, stay: 0.05}", "{S1: 0.9, fail: x, stay: 0.05}", "the probability of outcome fail in P(S0, <a>, .)", 10},
    {"unknown outcome state", "{S1: 0.9, fail: 0.05, stay: 0.05}", "{S9: 0.9, fail: 0.05, stay: 0.05}", "unknown task state 'S9' as an outcome of P(S0, <a>, .)", 10},
    {"unknown edge state", "[S1, S2]]", "[S1, S3]]", "unknown task state 'S3' in task.edges", 19},
    {"unknown start", "start: S0", "start: S7", "unknown task state 'S7' in task.start", 17},
    {"start is terminal", "start: S0", "start: S2", "task.start 'S2' is a terminal state", 17},
    {"terminal also in world.states", "terminal: [S2]", "terminal: [S1, S2]", "terminal state 'S1' must not be listed in world.states", 18},
    {"empty terminal list", "terminal: [S2]", "terminal: []", "task.terminal is empty", 18},
    {"edge not a pair", "[S1, S2]]", "[S1, S2, S0]]", "must be a pair [from, to], got 3 items", 19},
    {"duplicate edge", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S1], [S0, S1], [S1, S2]]", "duplicate task edge [S0, S1]", 19},
    {"cycle", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S1], [S1, S0], [S1, S2]]", "the task graph has a cycle: S0 -> S1 -> S0", 19},
    {"self loop", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S0], [S0, S1], [S1, S2]]", "the task graph has a cycle: S0 -> S0", 19},
    {"no path to terminal", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S1], [S0, S2]]", "task state 'S1' has no path to a terminal state", 11},
    {"edge out of terminal", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S1], [S1, S2], [S2, S0]]", "leaves terminal state 'S2'", 19},
    {"non-terminal state missing from world", "[S1, S2]]", "[S1, S2], [S0, S5]]", "unknown task state 'S5' in task.edges (task states are the keys of world.states", 19},
    {"malformed rule text", "\"Act(<y>, m0, {}, <a>) = 1\"", "\"Act(<y>, m0, {, <a>) = 1\"", "malformed Act rule \"Act(<y>, m0, {, <a>) = 1\": expected a message at column 15", 30},
    {"rule of the wrong kind", "\"IState(m0, <z>, m1) = 1\"", "\"Act(<z>, m0, {}, <a>) = 1\"", "malformed IState rule \"Act(<z>, m0, {}, <a>) = 1\": expected \"IState(\"", 24},
    {"rule missing parenthesis", "\"Comm(<z>, c0) = 1\"", "\"Comm(<z>, c0 = 1\"", "malformed Comm rule", 27},
    {"rule probability text", "\"Act(<y>, m0, {}, <a>) = 1\"", "\"Act(<y>, m0, {}, <a>) = lots\"", "the probability of Act rule 1 must be a number in [0, 1], got 'lots'", 30},
    {"rule probability above 1", "\"Act(<y>, m0, {}, <a>) = 1\"", "\"Act(<y>, m0, {}, <a>) = 2\"", "the probability of Act rule 1 must be in [0, 1], got 2", 30},
    {"unterminated name", "\"Act(<y>, m0, {}, <a>) = 1\"", "\"Act(<y, m0, {}, <a>) = 1\"", "unterminated <...> name", 30},
    {"structured rule unknown key", "{on: \"<x>\", in: \"*\", needs: [c0], do: \"<b>\", p: 1}", "{on: \"<x>\", in: \"*\", need: [c0], do: \"<b>\", p: 1}", "unknown key 'need' in Act rule 2", 31},
    {"structured rule missing do", "{on: \"<x>\", in: \"*\", needs: [c0], do: \"<b>\", p: 1}", "{on: \"<x>\", in: \"*\", needs: [c0], p: 1}", "Act rule 2 is missing the required key 'do'", 31},
    {"message listed twice", "needs: [c0]", "needs: [c0, c0]", "Act rule 2 lists message 'c0' twice", 31},
    {"bare star is a YAML alias", "in: \"*\"", "in: *", "write the wildcard as \"*\" in quotes", 31},
    {"trigger violated", "\"Act(<y>, m0, {}, <a>) = 1\"", "\"Act(<y>, m0, {}, <b>) = 1\"", "pairs action <b> with observation <y>, but <b> can only be done on its trigger <x>", 30},
    {"unknown class", "class: DAct-IS-Comm", "class: DAct-IS", "controller.class 'DAct-IS' is not a class of Section 3.5", 21},
    {"internal state with a space", "to: m2", "to: \"m 2\"", "is not a valid internal state name", 25},
    {"empty observation name", "{in: m1, on: \"<x>\"", "{in: m1, on: \"<>\"", "is not a valid name: empty <> name", 25},
    {"YAML syntax error", "edges: [[S0, S1], [S1, S2]]", "edges: [[S0, S1], [S1, S2]", "YAML syntax", 0},
    {"tab indentation", "    S1:\n", "\tS1:\n", "YAML syntax", 0},
    {"state without observe", "      observe: {\"<x>\": 0.5, \"<z>\": 0.5}\n", "", "world.states.S1 is missing the required key 'observe'", 12},
    {"observe as a list", "observe: {\"<y>\": 0.5, \"<x>\": 0.5}", "observe: [\"<y>\", \"<x>\"]", "world.states.S0.observe must be a mapping", 8},
    {"listed action twice", "act: {\"<b>\": {S2: 1}}", "act: {\"<b>\": {S2: 1}, \"<b> \": {S2: 1}}", "action <b> is listed twice for state 'S1'", 13},
};

}  // namespace

TEST_CASE("the base model of the error table is valid", "[reader]") {
  ReadResult r = read_model_string(kValid, "base.yaml");
  CHECK(r.model.state_count() == 3);
  CHECK(r.model.controller->act.size() == 2);
}

TEST_CASE("every invalid model is rejected with file:line and a message naming what is wrong", "[reader]") {
  for (const auto& c : kCases) {
    DYNAMIC_SECTION(c.what) {
      std::string text = mutate(c.find, c.replace);
      try {
        read_model_string(text, "m.yaml");
        FAIL("accepted: " << c.what);
      } catch (const InputError& e) {
        std::string what = e.what();
        INFO(what);
        CHECK(what.find(c.message) != std::string::npos);
        CHECK(what.rfind("m.yaml:", 0) == 0);
        if (c.line > 0) CHECK(e.loc().line == c.line);
      }
    }
  }
}

TEST_CASE("pathological inputs give an error, not a crash", "[reader]") {
  const std::string deep_list(5000, '[');
  const std::string cases[] = {"", "~", "[1, 2]", "just text", deep_list, std::string("format: mrsc/1\0robots: 1", 24),
                               "format: mrsc/1\nrobots: 1\nworld: {states: {S0: {observe: {}}}}\ntask: {start: S0, terminal: [T], edges: [[S0, T]]}\ncontroller:\n",
                               "? [a, b]\n: 1\n", "format: [mrsc/1]\n", "format: mrsc/1\nrobots: 99999999999999999999999\n"};
  for (const auto& text : cases) {
    CHECK_THROWS_AS(read_model_string(text, "x.yaml"), InputError);
  }
}

// Issue 12, defects 2 and 9: what the YAML layer let through or misreported.
TEST_CASE("bytes that are not UTF-8 are refused at their line and column, not passed on into names", "[reader][utf8]") {
  for (const char* bad : {"\xff", "\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    INFO("bytes " << bad);
    const std::string text = mutate("\"<y>\": 0.5,", std::string("\"<y") + bad + ">\": 0.5,");
    try {
      read_model_string(text, "m.yaml");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("m.yaml:8:20: error: the file is not valid UTF-8: byte 0x"));
    }
  }
  // Well-formed UTF-8 stays a name like any other.
  CHECK_NOTHROW(read_model_string(mutate("\"<y>\": 0.5,", "\"<y\xc3\xa9\xe2\x82\xac>\": 0.5,"), "m.yaml"));
}

TEST_CASE("a second YAML document in a model file is refused at its marker", "[reader][document]") {
  const std::string tail = "    - {on: \"<x>\", in: \"*\", needs: [c0], do: \"<b>\", p: 1}\n";
  try {
    read_model_string(mutate(tail, tail + "---\nname: other\n"), "m.yaml");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("m.yaml:32:1: error: a second YAML document"));
  }
  // One document, with or without the explicit start marker, is fine.
  CHECK_NOTHROW(read_model_string("---\n" + kValid, "m.yaml"));
}

// yaml-cpp 0.7's LoadAll never returns on these (a null document per turn until memory runs out);
// found by fuzz/layout_reader (tests/fuzz-regressions).
TEST_CASE("a stray comma after the document is a syntax error, not a hang", "[reader][document]") {
  for (const std::string& text : {std::string("  a: |\n ,"), std::string(",")}) {
    try {
      read_model_string(text, "m.yaml");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains("unexpected text after the end of the document"));
    }
  }
}

TEST_CASE("a name over the length limit gets a length message, as a key and as a value", "[reader][names]") {
  const std::string key(1030, 'S');
  try {
    read_model_string(mutate("{\"<y>\": 0.5, \"<x>\": 0.5}", "{\"<" + key + ">\": 0.5, \"<x>\": 0.5}"), "m.yaml");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("m.yaml:8:17: error: a value of 1032 characters: names may be at most 1000 characters"));
  }
  const std::string value(1001, 'S');
  try {
    read_model_string(mutate("start: S0", "start: " + value), "m.yaml");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("m.yaml:17:10: error: task.start"));
    CHECK_THAT(e.what(), Catch::Contains("is not a valid name: it is 1001 characters long; a name may have at most 1000"));
  }
}

TEST_CASE("a probability past a documented limit is refused naming that limit, even without parameters", "[reader][limits]") {
  // Before: all three said "number is too long" (the literal reader's reason), though the first two
  // are expressions that broke the expression's own limits, and the third never said the limit.
  auto with = [](const std::string& p) { return mutate("{\"<y>\": 0.5,", "{\"<y>\": \"" + p + "\","); };
  const std::string deep = std::string(300, '(') + "0.5" + std::string(300, ')');
  std::string sum = "0.0001";
  while (sum.size() <= 10000) sum += "+0.0001";
  CHECK_THROWS_WITH(read_model_string(with(deep), "m.yaml"), Catch::Contains("nested too deeply (more than 200 levels)"));
  CHECK_THROWS_WITH(read_model_string(with(sum), "m.yaml"), Catch::Contains("longer than 10000 characters") && Catch::Contains("characters in all"));
  CHECK_THROWS_WITH(read_model_string(with("0." + std::string(300, '5')), "m.yaml"), Catch::Contains("number is too long (more than 200 characters)"));
  CHECK_NOTHROW(read_model_string(with("((0.5))"), "m.yaml"));  // a constant expression is a probability
}

TEST_CASE("YAML nesting up to the documented depth reads and beyond it is refused", "[reader][depth]") {
  // docs/model-format.md: at most 499 levels, the top-level mapping counting as one (yaml-cpp's guard,
  // and the reader never recurses itself); the docs said 500 were accepted. 498 lists under the top
  // mapping get as far as the model's own checks, 499 do not.
  auto nested = [](int depth) { return "format: mrsc/1\nname: " + std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']') + "\n"; };
  CHECK_THROWS_WITH(read_model_string(nested(400), "m.yaml"), Catch::Contains("name must be a single value"));
  CHECK_THROWS_WITH(read_model_string(nested(498), "m.yaml"), Catch::Contains("name must be a single value"));
  CHECK_THROWS_WITH(read_model_string(nested(499), "m.yaml"), Catch::Contains("YAML nesting reaches 500 levels (the reader accepts at most 499"));
  CHECK_THROWS_WITH(read_model_string(nested(600), "m.yaml"), Catch::Contains("YAML nesting reaches 500 levels"));
}

TEST_CASE("a model file read from a device stops at the input limit, quickly", "[reader][size]") {
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(read_model_file("/dev/zero", 1 << 20), Catch::Contains("larger than the input limit of 1 MiB"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5.0);
}
