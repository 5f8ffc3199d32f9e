// The random model generator: reproducible, valid, covering every feature over the first 50 seeds;
// and the brute force on those models: exact identities that must hold for every model.
#include "support/RandomModel.hpp"

#include "support/BruteForce.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <sstream>

namespace mrsc::test {
namespace {

constexpr int kSeeds = 50;

// The validity rules of the reader (docs/model-format.md), checked directly on the plain model.
void check_valid(const Model& m) {
  const int n = m.state_count();
  REQUIRE(n >= 2);
  REQUIRE(m.robots >= 1);
  REQUIRE(m.robots <= 4);
  REQUIRE_FALSE(m.task.is_terminal(m.task.start));
  // A DAG whose every state reaches a terminal: repeatedly mark states with a marked child.
  std::vector<char> reaches(static_cast<std::size_t>(n), 0);
  for (StateId t : m.task.terminals) reaches[static_cast<std::size_t>(t)] = 1;
  for (int pass = 0; pass < n; ++pass)
    for (const auto& e : m.task.edges)
      if (reaches[static_cast<std::size_t>(e.to)]) reaches[static_cast<std::size_t>(e.from)] = 1;
  for (StateId s = 0; s < n; ++s) CHECK(reaches[static_cast<std::size_t>(s)]);
  for (const auto& e : m.task.edges) {
    CHECK_FALSE(m.task.is_terminal(e.from));
    CHECK(e.from != e.to);
  }
  for (StateId s = 0; s < n; ++s) {
    const auto& obs = m.world.O.of(s);
    const auto& acts = m.world.P.by_state[static_cast<std::size_t>(s)];
    if (m.task.is_terminal(s)) {
      CHECK(obs.empty());
      CHECK(acts.empty());
      continue;
    }
    CHECK(obs.size() <= 4);
    mpq_class sum = 0;
    for (const auto& w : obs) {
      CHECK(sgn(w.p.exact()) >= 0);
      sum += w.p.exact();
    }
    CHECK(sum <= 1);
    for (const auto& e : acts) {
      mpq_class total = 0;
      for (const auto& o : e.outcomes) {
        total += o.p.exact();
        if (o.kind == Outcome::Kind::Task) CHECK((o.target >= 0 && o.target < n));
      }
      CHECK(total == 1);
    }
  }
  REQUIRE(m.controller.has_value());
  CHECK(m.controller->messages.size() <= 3);
  CHECK(m.controller->istates.size() <= 3);
  for (const auto& r : m.controller->act) CHECK(std::is_sorted(r.needs.begin(), r.needs.end()));
}

// A model's every part, as text, to compare two models.
std::string fingerprint(const Model& m) {
  std::ostringstream out;
  out << m.robots << ' ' << m.state_count() << ' ' << (m.world.P.unlisted == UnlistedPolicy::Fail) << '\n';
  for (StateId s = 0; s < m.state_count(); ++s) {
    out << m.state_name(s) << ':';
    for (const auto& w : m.world.O.of(s)) out << ' ' << m.obs_name(w.obs) << '=' << w.p.text();
    for (const auto& e : m.world.P.by_state[static_cast<std::size_t>(s)])
      for (const auto& o : e.outcomes) out << ' ' << m.action_name(e.action) << "->" << static_cast<int>(o.kind) << o.target << '=' << o.p.text();
    out << '\n';
  }
  for (const auto& e : m.task.edges) out << e.from << '>' << e.to << ' ';
  for (const auto& r : m.controller->istate) out << "I" << r.in << r.on << r.to << r.p.text() << ' ';
  for (const auto& r : m.controller->comm) out << "C" << r.on << r.send << r.p.text() << ' ';
  for (const auto& r : m.controller->act) {
    out << "A" << r.on << r.in << r.action << r.p.text() << '{';
    for (MessageId c : r.needs) out << c << ',';
    out << "} ";
  }
  return out.str();
}

}  // namespace

TEST_CASE("The same seed gives the same random model and different seeds differ", "[random]") {
  CHECK(fingerprint(random_model(7)) == fingerprint(random_model(7)));
  CHECK(fingerprint(random_model(7)) != fingerprint(random_model(8)));
  RandomModelOptions three;
  three.robots = 3;
  CHECK(random_model(7, three).robots == 3);
}

TEST_CASE("Random models satisfy the rules the reader enforces", "[random]") {
  for (int seed = 0; seed < kSeeds; ++seed) {
    INFO("seed " << seed);
    check_valid(random_model(static_cast<std::uint64_t>(seed)));
  }
}

TEST_CASE("Over the first 50 seeds every feature appears at least three times", "[random]") {
  std::map<Feature, int> count;
  for (int seed = 0; seed < kSeeds; ++seed)
    for (Feature f : model_features(random_model(static_cast<std::uint64_t>(seed)))) ++count[f];
  for (Feature f : all_features()) {
    INFO(feature_name(f) << ": " << count[f] << " of " << kSeeds);
    CHECK(count[f] >= 3);
  }
}

// Identities of docs/semantics.md that hold for every model; stuck is computed on its own (the
// probability of entering the states from which no round can end), so the first one is a real check.
TEST_CASE("On random models the brute force's probabilities add up exactly", "[random][brute]") {
  int seen_stuck = 0, seen_success = 0, seen_failure = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    INFO("seed " << seed);
    const Model m = random_model(static_cast<std::uint64_t>(seed));
    BruteForceOptions options;
    options.horizon = 12;
    const BruteForceResult r = brute_force(m, options);
    CHECK(r.success + r.failure + r.stuck == 1);
    mpq_class in_terminals = 0;
    for (StateId t : m.task.terminals) {
      in_terminals += r.terminal[static_cast<std::size_t>(t)];
      CHECK(r.reach[static_cast<std::size_t>(t)] == r.terminal[static_cast<std::size_t>(t)]);
    }
    CHECK(in_terminals == r.success);
    CHECK(r.reach[static_cast<std::size_t>(m.task.start)] == 1);
    for (const auto& p : r.reach) CHECK((sgn(p) >= 0 && p <= 1));
    // Horizons grow with K and stay below the totals.
    for (std::size_t k = 1; k < r.success_within.size(); ++k) {
      CHECK(r.success_within[k - 1] <= r.success_within[k]);
      CHECK(r.failure_within[k - 1] <= r.failure_within[k]);
    }
    CHECK(r.success_within.back() <= r.success);
    CHECK(r.failure_within.back() <= r.failure);
    // ... toward them: Markov's inequality P(rounds > K) <= E[rounds] / (K + 1).
    if (r.expected_rounds) {
      const mpq_class not_ended = 1 - r.success_within.back() - r.failure_within.back();
      CHECK(not_ended <= *r.expected_rounds / (options.horizon + 1));
      CHECK(*r.expected_rounds >= 1);
    }
    if (r.expected_rounds_given_success) {
      // E[rounds · 1{success}] >= its partial sum over rounds 1..K.
      mpq_class partial = 0;
      for (std::size_t k = 1; k < r.success_within.size(); ++k)
        partial += mpq_class(static_cast<long>(k)) * (r.success_within[k] - r.success_within[k - 1]);
      CHECK(partial <= *r.expected_rounds_given_success * r.success);
      CHECK(*r.expected_rounds_given_success >= 1);
    }
    seen_stuck += sgn(r.stuck) > 0;
    seen_success += sgn(r.success) > 0;
    seen_failure += sgn(r.failure) > 0;
  }
  // The generator's models are not degenerate: each kind of ending occurs.
  CHECK(seen_stuck >= 3);
  CHECK(seen_success >= 10);
  CHECK(seen_failure >= 10);
}

TEST_CASE("Every round of a random model's initial state is an exact distribution", "[random][brute]") {
  for (int seed = 0; seed < kSeeds; ++seed) {
    INFO("seed " << seed);
    const Model m = random_model(static_cast<std::uint64_t>(seed));
    SystemState start{m.task.start, std::vector<IStateId>(static_cast<std::size_t>(m.robots), m.controller->initial), {}};
    mpq_class total = 0;
    for (const auto& [end, p] : round_distribution(m, start)) {
      CHECK(sgn(p) > 0);
      total += p;
    }
    CHECK(total == 1);
  }
}

}  // namespace mrsc::test
