// The population world's O and P against their definition in docs/semantics.md, written out
// literally: every subset of the other robots seen, every reading of each seen robot, and the task's
// verdict on hand-made allocations.
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/world/PopulationWorld.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <string>

using namespace mrsc;

namespace {

Model load(const std::string& text) { return read_model_string(text, "test.yaml").model; }

const std::string kWorld = R"(format: mrsc/1
robots: 5
world:
  kind: population
  roles: [Red, Yellow, Blue]
  view: {others: VIEW, self: SELF}
  MISPERCEIVE
  observations:
    "<mostly-yellow>": {Yellow: ">= 50%"}
    "<red-no-blue>": {self: Red, Blue: "= 0%"}
    "<some-blue>": {Blue: "> 0%", Red: "< 2/3"}
  actions:
    "<R_Yellow>": {switch: Yellow, p: 1/3}
    "<R_Blue>": {switch: Blue}
    "<R_Red>": {switch: Red}
task:
  states:
    A: {Red: 5}
    B: {Red: 3, Yellow: 2}
    C: {Red: 3, Blue: 2}
    D: {Red: 2, Yellow: 3}
    E: {Yellow: 5}
  CORRIDOR
  start: A
  terminal: [E]
  edges: [[A, B], [B, C], [B, D], [C, E], [D, E]]
)";

std::string world(const char* view, const char* self, const char* misperceive = "", const char* corridor = "") {
  std::string t = kWorld;
  auto put = [&](const std::string& key, const std::string& value) { t.replace(t.find(key), key.size(), value); };
  put("VIEW", view);
  put("SELF", self);
  put("MISPERCEIVE", misperceive);
  put("CORRIDOR", corridor);
  return t;
}

// The observation distribution by its definition: robots numbered, every subset of `others` robots
// among the rest equally likely, each seen robot read as each role with its misperception, the first
// predicate (in file order) that holds observed.
std::map<std::string, mpq_class> literal_observation(const Model& m, const std::vector<int>& role_of, int me) {
  const Population& p = *m.population;
  const int N = static_cast<int>(role_of.size());
  const int R = p.roles.size();
  std::vector<int> rest;
  for (int i = 0; i < N; ++i)
    if (i != me) rest.push_back(i);
  std::map<std::string, mpq_class> out;
  long subsets = 0;
  std::vector<std::pair<std::vector<int>, mpq_class>> views;  // perceived counts and probability weight
  for (unsigned mask = 0; mask < (1u << rest.size()); ++mask) {
    if (__builtin_popcount(mask) != p.view_others) continue;
    ++subsets;
    std::vector<int> seen;
    for (std::size_t i = 0; i < rest.size(); ++i)
      if (mask & (1u << i)) seen.push_back(role_of[static_cast<std::size_t>(rest[i])]);
    // Every reading of the seen robots, robot by robot.
    std::vector<std::pair<std::vector<int>, mpq_class>> readings{{std::vector<int>(static_cast<std::size_t>(R), 0), mpq_class(1)}};
    for (int r : seen) {
      std::vector<std::pair<std::vector<int>, mpq_class>> next;
      for (const auto& [counts, w] : readings)
        for (int as = 0; as < R; ++as) {
          mpq_class q = 0;
          if (p.misperceive.empty()) q = as == r ? 1 : 0;
          else {
            q = as == r ? mpq_class(1) : p.misperceive[static_cast<std::size_t>(r)][static_cast<std::size_t>(as)].exact();
            if (as == r)
              for (int o = 0; o < R; ++o)
                if (o != r) q -= p.misperceive[static_cast<std::size_t>(r)][static_cast<std::size_t>(o)].exact();
          }
          if (sgn(q) == 0) continue;
          auto c = counts;
          ++c[static_cast<std::size_t>(as)];
          next.emplace_back(c, w * q);
        }
      readings = next;
    }
    for (auto& [counts, w] : readings) {
      if (p.view_self) ++counts[static_cast<std::size_t>(role_of[static_cast<std::size_t>(me)])];
      views.emplace_back(counts, w);
    }
  }
  const int total_seen = p.view_others + (p.view_self ? 1 : 0);
  for (const auto& [counts, w] : views) {
    for (const auto& pred : p.observations) {
      bool ok = pred.self.empty() || std::find(pred.self.begin(), pred.self.end(), role_of[static_cast<std::size_t>(me)]) != pred.self.end();
      for (const auto& c : pred.conditions) {
        mpq_class share(counts[static_cast<std::size_t>(c.role)], total_seen);
        share.canonicalize();
        ok = ok && c.holds(share);
      }
      if (ok) {
        out[m.obs_name(pred.obs)] += w / subsets;
        break;
      }
    }
  }
  for (auto& [x, q] : out) q.canonicalize();
  return out;
}

std::map<std::string, mpq_class> world_observation(const Model& m, const WorldFunctions& w, const std::vector<int>& role_of, int me) {
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(w.role_count()), 0);
  for (int r : role_of) ++counts[static_cast<std::size_t>(r)];
  std::vector<ObservationChance<Probability>> chances;
  w.observe(0, counts.data(), role_of[static_cast<std::size_t>(me)], chances);
  std::map<std::string, mpq_class> out;
  for (const auto& c : chances) out[m.obs_name(c.obs)] += c.p.exact();
  // The double form is the same distribution, to rounding.
  std::vector<ObservationChance<double>> d;
  w.observe(0, counts.data(), role_of[static_cast<std::size_t>(me)], d);
  REQUIRE(d.size() == chances.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    CHECK(d[i].obs == chances[i].obs);
    CHECK(d[i].p == Approx(chances[i].p.value()).epsilon(1e-12));
  }
  return out;
}

}  // namespace

TEST_CASE("A robot's observation is the first predicate holding on a uniformly drawn view, exactly", "[world][population]") {
  const char* misperceptions[] = {"", "misperceive: {Blue: {Red: 1/4, Yellow: 1/8}, Red: {Yellow: 1/3}}"};
  const std::vector<std::vector<int>> allocations = {{0, 0, 0, 0, 0}, {0, 0, 0, 1, 1}, {0, 1, 2, 1, 2}, {2, 2, 2, 0, 1}, {1, 1, 1, 1, 0}};
  for (const char* view : {"1", "2", "4"})
    for (const char* self : {"false", "true"})
      for (const char* mis : misperceptions) {
        const Model m = load(world(view, self, mis));
        const auto w = make_world(m);
        for (const auto& alloc : allocations)
          for (int me = 0; me < 5; ++me) {
            INFO("view " << view << " self " << self << " misperceive '" << mis << "' robot " << me);
            CHECK(world_observation(m, *w, alloc, me) == literal_observation(m, alloc, me));
          }
      }
}

TEST_CASE("An applied switch is judged against the targets: a child first, then its own, another, the corridor", "[world][population]") {
  const Model m = load(world("2", "false", "", "corridors: {B: {Red: \">= 40%\"}}"));
  const auto functions = make_world(m);
  const auto& w = dynamic_cast<const PopulationWorld&>(*functions);
  auto id = [&](const char* s) { return *m.world.states.find(s); };
  auto action = [&](const char* a) { return *m.world.actions.find(a); };
  using K = ActionOutcome<Probability>::Kind;
  std::vector<ActionOutcome<Probability>> out;
  const RoleId Red = 0, Yellow = 1, Blue = 2;

  SECTION("a switch that reaches a child's allocation moves the task there") {
    std::vector<std::uint32_t> roles{4, 1, 0};  // one Yellow already; the second makes B
    w.apply(id("A"), roles.data(), Red, action("<R_Yellow>"), out);
    REQUIRE(out.size() == 2);  // the switch takes effect with 1/3, else nothing happens
    CHECK(out[0].kind == K::Move);
    CHECK(out[0].task == id("B"));
    CHECK(out[0].role == Yellow);
    CHECK(out[0].p.exact() == mpq_class(1, 3));
    CHECK(out[1].kind == K::Stay);
    CHECK(out[1].role == Red);
    CHECK(out[1].p.exact() == mpq_class(2, 3));
  }
  SECTION("of two states with one allocation, the child wins: B's child D and E's path") {
    std::vector<std::uint32_t> roles{3, 2, 0};  // in B; one more Yellow makes D = {Red 2, Yellow 3}
    w.apply(id("B"), roles.data(), Red, action("<R_Yellow>"), out);
    CHECK(out[0].kind == K::Move);
    CHECK(out[0].task == id("D"));
  }
  SECTION("back into the state's own allocation is no event") {
    std::vector<std::uint32_t> roles{2, 2, 1};  // in B, one Blue robot away from B's allocation
    w.apply(id("B"), roles.data(), Blue, action("<R_Red>"), out);
    REQUIRE(out.size() == 1);
    CHECK(out[0].kind == K::Stay);
    CHECK(out[0].role == Red);
  }
  SECTION("another state's allocation, out of order, is a failure") {
    std::vector<std::uint32_t> roles{4, 1, 0};  // in B's task state but at {4,1,0}: one more Red is A's
    w.apply(id("B"), roles.data(), Yellow, action("<R_Red>"), out);
    CHECK(out[0].kind == K::Failure);
  }
  SECTION("leaving the corridor is a failure, a child's allocation outside it is not") {
    std::vector<std::uint32_t> roles{2, 2, 1};
    w.apply(id("B"), roles.data(), Red, action("<R_Blue>"), out);  // Red 1 of 5 = 20% < 40%
    CHECK(out[0].kind == K::Failure);
    std::vector<std::uint32_t> to_d{3, 2, 0};
    w.apply(id("B"), to_d.data(), Red, action("<R_Yellow>"), out);  // D has Red 40%: inside anyway
    CHECK(out[0].kind == K::Move);
  }
  SECTION("reaching a terminal child is a success, and switching to one's own role changes nothing") {
    std::vector<std::uint32_t> roles{1, 4, 0};
    w.apply(id("D"), roles.data(), Red, action("<R_Yellow>"), out);
    CHECK(out[0].kind == K::Success);
    CHECK(out[0].task == id("E"));
    w.apply(id("D"), roles.data(), Yellow, action("<R_Yellow>"), out);
    REQUIRE(out.size() == 1);
    CHECK(out[0].kind == K::Stay);
    CHECK(w.inert(id("D"), Yellow, action("<R_Yellow>")));
    CHECK_FALSE(w.inert(id("D"), Red, action("<R_Yellow>")));
  }
}

TEST_CASE("The population world refuses what N robots cannot do, naming the line", "[world][population]") {
  auto error_of = [](const std::string& text) {
    try {
      Model m = load(text);
      make_world(m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string view_too_big = world("5", "false");
  CHECK_THAT(error_of(view_too_big), Catch::Contains("test.yaml:6:") && Catch::Contains("only 4 others"));
  std::string shares = world("2", "false");
  shares.replace(shares.find("B: {Red: 3, Yellow: 2}"), 22, "B: {Red: 70%, Yellow: 30%}");
  CHECK_THAT(error_of(shares), Catch::Contains("test.yaml:19:8:") && Catch::Contains("70% of the robots to forage Red, which is 3.5 of 5") && Catch::Contains("not a whole number"));
  std::string twins = world("2", "false");
  twins.replace(twins.find("D: {Red: 2, Yellow: 3}"), 22, "D: {Red: 3, Blue: 2}");
  CHECK_THAT(error_of(twins), Catch::Contains("'C' and 'D', both children of 'B', share an allocation"));
}
