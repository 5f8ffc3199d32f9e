// The generated world (docs/construction.md, "The observation function" and "The transition
// function"): exact sums, hand-computed values, which actions are listed, and the file round trip.
#include "TestLayouts.hpp"

#include "mrsc/construction/ModelBuilder.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <catch2/catch.hpp>

#include <map>

using namespace mrsc;
using namespace mrsc::construction;
using namespace mrsc::construction::test;

namespace {

mpq_class q(long n, long d) {
  mpq_class v(n, d);
  v.canonicalize();
  return v;
}

// A state with a true <FLUSH R B> site and a <CORNER R B> nook, so that each trigger can also be
// perceived by misreading the other site (worked by hand below).
const std::string kMixed =
    "format: mrsc-construction/1\n"
    "states:\n"
    "  A: |\n"
    "    .  .  .  .\n"
    "    R  B  .  .\n"
    "    .  .  .  .\n"
    "    .  .  R  .\n"
    "    .  .  G  B\n"
    "  B: |\n"
    "    G  .  .  .\n"
    "    R  B  .  .\n"
    "    .  .  .  .\n"
    "    .  .  R  .\n"
    "    .  .  G  B\n"
    "  C: |\n"
    "    .  .  .  .\n"
    "    R  B  .  .\n"
    "    .  .  .  .\n"
    "    .  .  R  Y\n"
    "    .  .  G  B\n"
    "start: A\n"
    "terminal: [B, C]\n"
    "edges:\n"
    "  - [A, B, \"<G RIGHT FLUSH R B>\"]\n"
    "  - [A, C, \"<Y CORNER R B>\"]\n";

std::map<std::string, mpq_class> observe(const Model& m, const std::string& state) {
  std::map<std::string, mpq_class> out;
  for (const auto& w : m.world.O.of(*m.world.states.find(state))) out[m.obs_name(w.obs)] = w.p.exact();
  return out;
}

// P(state, action, .) by outcome name; empty when the state does not list the action.
std::map<std::string, mpq_class> outcomes(const Model& m, const std::string& state, const std::string& action) {
  std::map<std::string, mpq_class> out;
  auto a = m.world.actions.find(action);
  if (!a) return out;
  const ActionEffect* e = m.world.P.find(*m.world.states.find(state), *a);
  if (!e) return out;
  for (const auto& o : e->outcomes) {
    const std::string name = o.kind == Outcome::Kind::Task ? m.state_name(o.target)
                             : o.kind == Outcome::Kind::Fail ? "fail" : "stay";
    out[name] += o.p.exact();
  }
  return out;
}

Layout task(const char* name) { return read_layout_file(example_path(name)); }

}  // namespace

TEST_CASE("O gives each site 1/n of perceive and misreads FLUSH and CORNER at 11.5% and 1%") {
  const Model m = build_model(task("task1.yaml"));
  using Q = std::map<std::string, mpq_class>;
  CHECK(observe(m, "S1") == Q{{"<FLUSH R B>", q(885, 2000)}, {"<FLUSH B R>", q(885, 2000)},
                              {"<CORNER R B>", q(115, 2000)}, {"<CORNER B R>", q(115, 2000)}});
  const auto s2 = observe(m, "S2");
  CHECK(s2.at("<CORNER G B>") == q(99, 300));
  CHECK(s2.at("<FLUSH G B>") == q(1, 300));
  CHECK(s2.at("<FLUSH R G>") == q(885, 3000));
  CHECK(s2.at("<CORNER R G>") == q(115, 3000));
  CHECK(s2.size() == 6);
}

TEST_CASE("P of a trigger seen both truly and by misreading, worked by hand") {
  // A has 5 sites. <FLUSH R B>: the true flush site reads so with 0.885, the <CORNER R B> nook with
  // 0.01; so a robot that perceived <FLUSH R B> is at the true site with 0.885/0.895 = 177/179.
  SECTION("misread: fail") {
    const Model m = build_model(read_layout_string(kMixed, "mixed.yaml"));
    CHECK(observe(m, "A").at("<FLUSH R B>") == q(179, 1000));   // (0.885 + 0.01) / 5
    CHECK(observe(m, "A").at("<CORNER R B>") == q(221, 1000));  // (0.99 + 0.115) / 5
    using Q = std::map<std::string, mpq_class>;
    // 177/179 * 0.985 places G in front of R: state B; the rest fails.
    CHECK(outcomes(m, "A", "<G RIGHT FLUSH R B>") == Q{{"B", q(34869, 35800)}, {"fail", q(931, 35800)}});
    // <CORNER R B>: the nook with 0.99, the flush site misread with 0.115: 198/221 * 0.78 = 297/425.
    CHECK(outcomes(m, "A", "<Y CORNER R B>") == Q{{"C", q(297, 425)}, {"fail", q(128, 425)}});
  }
  SECTION("misread: stay") {
    const Model m = build_model(read_layout_string(kMixed + "noise: {misread: stay}\n", "mixed.yaml"));
    using Q = std::map<std::string, mpq_class>;
    CHECK(outcomes(m, "A", "<G RIGHT FLUSH R B>") ==
          Q{{"B", q(34869, 35800)}, {"fail", q(531, 35800)}, {"stay", q(2, 179)}});
  }
  SECTION("noise off") {
    const Model m = build_model(read_layout_string(kMixed, "mixed.yaml"), BuildOptions{false, true});
    using Q = std::map<std::string, mpq_class>;
    CHECK(outcomes(m, "A", "<G RIGHT FLUSH R B>") == Q{{"B", 1}});
    CHECK(outcomes(m, "A", "<Y CORNER R B>") == Q{{"C", 1}});
    CHECK(observe(m, "A").count("<CORNER B R>") == 0);
  }
}

TEST_CASE("Every distribution is exact: O sums to perceive, every P to 1") {
  for (const char* name : {"task1.yaml", "task2.yaml"}) {
    for (bool all : {false, true}) {
      for (bool off : {false, true}) {
        Layout l = task(name);
        l.noise.perceive = q(2, 7);
        const Model m = build_model(l, BuildOptions{all, off});
        INFO(name << " all-actions " << all << " noise-off " << off);
        for (StateId s = 0; s < m.state_count(); ++s) {
          if (m.task.is_terminal(s)) {
            CHECK(m.world.O.of(s).empty());
            CHECK(m.world.P.by_state[static_cast<std::size_t>(s)].empty());
            continue;
          }
          mpq_class o = 0;
          for (const auto& w : m.world.O.of(s)) {
            CHECK(sgn(w.p.exact()) > 0);
            o += w.p.exact();
          }
          CHECK(o == q(2, 7));
          for (const auto& e : m.world.P.by_state[static_cast<std::size_t>(s)]) {
            mpq_class p = 0;
            for (const auto& out : e.outcomes) p += out.p.exact();
            CHECK(p == 1);
          }
        }
      }
    }
  }
}

TEST_CASE("A state lists an action exactly when the action's trigger can be perceived there") {
  for (const char* name : {"task1.yaml", "task2.yaml"}) {
    for (bool all : {false, true}) {
      for (bool off : {false, true}) {
        const Model m = build_model(task(name), BuildOptions{all, off});
        REQUIRE(m.world.P.unlisted == UnlistedPolicy::Stay);
        for (ActionId a = 0; a < m.world.actions.size(); ++a) {
          const auto trigger = m.world.action_specs.at(static_cast<std::size_t>(a)).trigger;
          REQUIRE(trigger);
          // The trigger is the action's own pair: "<G RIGHT FLUSH R B>" on "<FLUSH R B>".
          CHECK(m.obs_name(*trigger) == Placement::parse(m.action_name(a))->trigger().name());
          for (StateId s = 0; s < m.state_count(); ++s) {
            if (m.task.is_terminal(s)) continue;
            INFO(name << " " << m.state_name(s) << " " << m.action_name(a));
            CHECK((m.world.P.find(s, a) != nullptr) == (m.world.O.probability_exact(s, *trigger).exact() > 0));
          }
        }
      }
    }
  }
}

TEST_CASE("Every edge's action leads along the edge, surely when the noise is off") {
  for (const char* name : {"task1.yaml", "task2.yaml"}) {
    const Layout l = task(name);
    const Model noisy = build_model(l), quiet = build_model(l, BuildOptions{false, true});
    for (const auto& e : l.edges) {
      const std::string from = l.states[static_cast<std::size_t>(e.from)].name, to = l.states[static_cast<std::size_t>(e.to)].name;
      INFO(from << " -> " << to << " by " << e.action.name());
      CHECK(outcomes(quiet, from, e.action.name()) == std::map<std::string, mpq_class>{{to, 1}});
      const auto p = outcomes(noisy, from, e.action.name());
      CHECK(p.count(to) == 1);
      CHECK(p.at(to) < 1);
    }
  }
  // Task 2's S6a lists <Y CORNER G B> (an S6b edge's action) and it makes S6a's own edge to S7a.
  const Model m = build_model(task("task2.yaml"), BuildOptions{false, true});
  CHECK(outcomes(m, "S6a", "<Y CORNER G B>") == std::map<std::string, mpq_class>{{"S7a", 1}});
}

TEST_CASE("A placement whose result is no task state fails, and one whose pair is gone is unlisted") {
  const Model m = build_model(task("task1.yaml"));
  using Q = std::map<std::string, mpq_class>;
  CHECK(outcomes(m, "S1", "<R LEFT FLUSH B R>") == Q{{"fail", 1}});  // Table 5.1's aliasing failure
  CHECK(outcomes(m, "S1", "<G CORNER B R>") == Q{{"fail", 1}});      // only a misread <FLUSH B R>
  CHECK(outcomes(m, "S2", "<G RIGHT FLUSH R B>").empty());          // <FLUSH R B> is gone in S2
  CHECK(outcomes(m, "S1", "<G RIGHT FLUSH R B>") == Q{{"S2", q(197, 200)}, {"fail", q(3, 200)}});
  CHECK(outcomes(m, "S2", "<Y CORNER G B>") == Q{{"S3", q(39, 50)}, {"fail", q(11, 50)}});
}

TEST_CASE("With all actions, the model lists every placement on every perceivable pair and keeps the edges' effects") {
  const Layout l = task("task1.yaml");
  const Model edges_only = build_model(l), all = build_model(l, BuildOptions{true, false});
  CHECK(all.world.actions.size() > edges_only.world.actions.size());
  for (StateId s = 0; s < all.state_count(); ++s) {
    if (all.task.is_terminal(s)) continue;
    const std::string state = all.state_name(s);
    for (const auto& w : all.world.O.of(s)) {
      const auto x = Observation::parse(all.obs_name(w.obs)).value();
      for (int c = 0; c < kColourCount; ++c) {
        std::vector<Placement> fits;
        if (x.kind == SiteKind::Flush) {
          fits.push_back({static_cast<Colour>(c), PlacementKind::RightFlush, x.right, x.left});
          fits.push_back({static_cast<Colour>(c), PlacementKind::LeftFlush, x.right, x.left});
        } else {
          fits.push_back({static_cast<Colour>(c), PlacementKind::Corner, x.right, x.left});
        }
        for (const auto& p : fits) {
          INFO(state << " " << p.name());
          CHECK_FALSE(outcomes(all, state, p.name()).empty());
        }
      }
    }
    for (const auto& e : l.edges) CHECK(outcomes(all, state, e.action.name()) == outcomes(edges_only, state, e.action.name()));
  }
}

TEST_CASE("Lowering perceive scales O and leaves P unchanged") {
  Layout l = task("task2.yaml");
  const Model full = build_model(l);
  l.noise.perceive = q(1, 4);
  const Model quarter = build_model(l);
  for (StateId s = 0; s < full.state_count(); ++s) {
    if (full.task.is_terminal(s)) continue;
    auto a = observe(full, full.state_name(s)), b = observe(quarter, full.state_name(s));
    REQUIRE(a.size() == b.size());
    for (const auto& [x, p] : a) CHECK(b.at(x) == p / 4);
    for (ActionId act = 0; act < full.world.actions.size(); ++act)
      CHECK(outcomes(full, full.state_name(s), full.action_name(act)) == outcomes(quarter, full.state_name(s), full.action_name(act)));
  }
}

TEST_CASE("The model keeps the layout's task, robots and name") {
  const Layout l = task("task2.yaml");
  const Model m = build_model(l);
  CHECK(m.name == "Construction Task 2");
  CHECK(m.robots == 8);
  CHECK(m.state_name(m.task.start) == "S1");
  REQUIRE(m.task.terminals.size() == 2);
  CHECK(m.state_name(m.task.terminals[0]) == "Ta");
  CHECK(m.state_name(m.task.terminals[1]) == "Tb");
  CHECK(m.task.edges.size() == 13);  // 14 layout edges, S6b -> S7b listed twice
  for (const auto& e : l.edges)
    CHECK(m.task.is_edge(*m.world.states.find(l.states[static_cast<std::size_t>(e.from)].name),
                         *m.world.states.find(l.states[static_cast<std::size_t>(e.to)].name)));
}

TEST_CASE("The written model reads back to the same model") {
  for (const char* name : {"task1.yaml", "task2.yaml"}) {
    for (bool all : {false, true}) {
      const Model m = build_model(task(name), BuildOptions{all, false});
      const std::string text = write_model_yaml(m);
      const ReadResult r = read_model_string(text, "generated.yaml");
      CHECK(r.warnings.empty());
      Model back = r.model;
      back.file.clear();
      CHECK(write_model_yaml(back) == text);
      for (StateId s = 0; s < m.state_count(); ++s) {
        if (m.task.is_terminal(s)) continue;
        CHECK(observe(back, m.state_name(s)) == observe(m, m.state_name(s)));
      }
    }
  }
}
