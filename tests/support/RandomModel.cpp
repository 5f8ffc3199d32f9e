// The random model generator (valid by construction, small enough for the brute force) and the
// feature report that shows which parts of docs/semantics.md a model can exercise.
#include "support/RandomModel.hpp"

#include "mrsc/model/Errors.hpp"
#include "support/ModelBuilder.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

namespace mrsc::test {
namespace {

// splitmix64: tiny, and the same numbers on every platform (std:: distributions are not).
class Rng {
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }  // 0..n-1, n >= 1
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool chance(int num, int den) { return below(den) < num; }

private:
  std::uint64_t state_;
};

Probability fraction(long num, long den) { return Probability(mpq_class(num, den)); }

// A rule probability: mostly deterministic, often a simple fraction, sometimes 0.
Probability rule_probability(Rng& rng) {
  switch (rng.below(12)) {
    case 6: return fraction(1, 2);
    case 7: return fraction(1, 3);
    case 8: return fraction(2, 3);
    case 9: return fraction(1, 4);
    case 10: return fraction(3, 4);
    case 11: return Probability::zero();
    default: return Probability::one();
  }
}

// k distinct values out of 0..n-1 (k <= n), in random order.
std::vector<int> pick_distinct(Rng& rng, int n, int k) {
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < k; ++i) std::swap(all[static_cast<std::size_t>(i)], all[static_cast<std::size_t>(rng.between(i, n - 1))]);
  all.resize(static_cast<std::size_t>(k));
  return all;
}

// Built with += rather than "m" + std::to_string(i), which trips a false -Wrestrict in GCC 12.
std::string numbered(const char* prefix, std::uint64_t i, const char* suffix = "") {
  std::string s = prefix;
  s += std::to_string(i);
  s += suffix;
  return s;
}
std::string obs_name(int i) { return numbered("<o", static_cast<std::uint64_t>(i), ">"); }
std::string action_name(int i) { return numbered("<a", static_cast<std::uint64_t>(i), ">"); }
std::string istate_name(int i) { return numbered("m", static_cast<std::uint64_t>(i)); }
std::string message_name(int i) { return numbered("c", static_cast<std::uint64_t>(i)); }

void check_options(const RandomModelOptions& o) {
  if (o.robots < 0 || o.min_task_states < 2 || o.max_task_states < o.min_task_states || o.max_istates < 1 ||
      o.max_messages < 0 || o.max_messages > kMaxMessages || o.max_observations < 1 || o.max_actions < 1)
    throw InputError("random_model: inconsistent options");
}

}  // namespace

// Validity, by construction: the task positions 0..n-1 are a topological order and edges only go
// forward (a DAG); every position j > 0 has a parent and every non-terminal a child, and the last
// position is terminal, so every state reaches a terminal; the start (position 0) is not terminal;
// every non-terminal state gives 1..max_observations distinct observations with probabilities
// w_i / D summing to <= 1; every listed distribution is w_i / Σw over distinct targets (exactly 1);
// targets are task states, fail or stay; terminals get no observations or actions; no action has a
// trigger; at most max_messages messages. ReaderRoundTripTest checks all this with the reader.
Model random_model(std::uint64_t seed, const RandomModelOptions& o) {
  check_options(o);
  Rng rng(seed);
  ModelBuilder b;
  b.name(numbered("random-", seed));
  const int robots = o.robots > 0 ? o.robots : rng.between(1, 4);
  b.robots(robots);

  // ---- Task DAG over positions 0..n-1 ----
  const int n = rng.between(o.min_task_states, o.max_task_states);
  std::vector<char> terminal;  // the last position is always terminal
  for (int i = 0; i < n; ++i) terminal.push_back(i == n - 1 ? 1 : 0);
  if (n >= 3 && rng.chance(1, 2)) terminal[static_cast<std::size_t>(rng.between(1, n - 2))] = 1;
  std::set<std::pair<int, int>> edges;
  for (int j = 1; j < n; ++j) {
    std::vector<int> parents;
    for (int i = 0; i < j; ++i)
      if (!terminal[static_cast<std::size_t>(i)]) parents.push_back(i);
    // Half the time the previous position, so that long paths (several rounds) are common.
    const bool chain = !terminal[static_cast<std::size_t>(j - 1)] && rng.chance(1, 2);
    edges.insert({chain ? j - 1 : parents[static_cast<std::size_t>(rng.below(static_cast<int>(parents.size())))], j});
  }
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (terminal[static_cast<std::size_t>(i)]) continue;
    for (int j = i + 1; j < n; ++j)
      if (rng.chance(1, 5)) edges.insert({i, j});
    bool has_child = std::any_of(edges.begin(), edges.end(), [&](const auto& e) { return e.first == i; });
    if (!has_child) edges.insert({i, rng.between(i + 1, n - 1)});
  }
  for (const auto& [i, j] : edges) children[static_cast<std::size_t>(i)].push_back(j);

  // Names: the reader numbers the non-terminal states first, then the terminals; name them so.
  std::vector<std::string> name(static_cast<std::size_t>(n));
  int next_id = 0;
  for (int i = 0; i < n; ++i)
    if (!terminal[static_cast<std::size_t>(i)]) name[static_cast<std::size_t>(i)] = numbered("S", static_cast<std::uint64_t>(next_id++));
  for (int i = 0; i < n; ++i)
    if (terminal[static_cast<std::size_t>(i)]) name[static_cast<std::size_t>(i)] = numbered("S", static_cast<std::uint64_t>(next_id++));
  for (int i = 0; i < n; ++i)
    if (!terminal[static_cast<std::size_t>(i)]) b.state(name[static_cast<std::size_t>(i)]);
  for (int i = 0; i < n; ++i)
    if (terminal[static_cast<std::size_t>(i)]) b.terminal(name[static_cast<std::size_t>(i)]);
  b.start(name[0]);
  for (const auto& [i, j] : edges) b.edge(name[static_cast<std::size_t>(i)], name[static_cast<std::size_t>(j)]);

  std::vector<int> live;  // the non-terminal positions
  for (int i = 0; i < n; ++i)
    if (!terminal[static_cast<std::size_t>(i)]) live.push_back(i);
  // Sometimes a dead state: it gives only an observation of its own, on which no rule acts.
  const int dead = (live.size() >= 2 && rng.chance(1, 4))
                       ? live[static_cast<std::size_t>(rng.between(1, static_cast<int>(live.size()) - 1))]
                       : -1;

  // ---- World: observations ----
  const int n_obs = rng.between(std::min(2, o.max_observations), o.max_observations);
  std::vector<std::vector<int>> observed(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (terminal[static_cast<std::size_t>(i)]) continue;
    auto xs = i == dead ? std::vector<int>{n_obs} : pick_distinct(rng, n_obs, rng.between(1, n_obs));
    std::vector<long> w;
    long total = rng.chance(1, 3) ? rng.between(1, 2) : 0;  // the weight of ⊥
    for (std::size_t k = 0; k < xs.size(); ++k) w.push_back(rng.between(1, 3)), total += w.back();
    for (std::size_t k = 0; k < xs.size(); ++k)
      b.observe(name[static_cast<std::size_t>(i)], obs_name(xs[k]), fraction(w[k], total));
    observed[static_cast<std::size_t>(i)] = xs;
  }

  // ---- World: actions ----
  const int n_act = rng.between(1, o.max_actions);
  std::vector<std::vector<int>> listed(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (terminal[static_cast<std::size_t>(i)]) continue;
    const auto& kids = children[static_cast<std::size_t>(i)];
    std::vector<int> non_edge;  // task states that are neither i nor a child of i
    for (int j = 0; j < n; ++j)
      if (j != i && std::find(kids.begin(), kids.end(), j) == kids.end()) non_edge.push_back(j);
    for (int a = 0; a < n_act; ++a)
      if (rng.chance(3, 5)) listed[static_cast<std::size_t>(i)].push_back(a);
    if (listed[static_cast<std::size_t>(i)].empty()) listed[static_cast<std::size_t>(i)].push_back(rng.below(n_act));
    for (int a : listed[static_cast<std::size_t>(i)]) {
      const int count = rng.chance(1, 2) ? 1 : (rng.chance(2, 3) ? 2 : 3);
      std::vector<std::string> targets;
      for (int t = 0; t < count; ++t) {
        std::string target;
        // The first action a state lists always leads to a child first, so that progress is possible.
        const bool progress = t == 0 && (a == listed[static_cast<std::size_t>(i)].front() || rng.chance(3, 4));
        const int kind = progress ? 0 : rng.below(6);
        if (kind <= 1) target = name[static_cast<std::size_t>(kids[static_cast<std::size_t>(rng.below(static_cast<int>(kids.size())))])];
        else if (kind == 2) target = "stay";
        else if (kind == 3) target = "fail";
        else if (kind == 4) target = name[static_cast<std::size_t>(i)];
        else if (!non_edge.empty()) target = name[static_cast<std::size_t>(non_edge[static_cast<std::size_t>(rng.below(static_cast<int>(non_edge.size())))])];
        if (!target.empty() && std::find(targets.begin(), targets.end(), target) == targets.end()) targets.push_back(target);
      }
      if (targets.empty()) targets.push_back(name[static_cast<std::size_t>(kids.front())]);
      std::vector<long> w;
      long total = 0;
      for (std::size_t k = 0; k < targets.size(); ++k) w.push_back(rng.between(1, 3)), total += w.back();
      for (std::size_t k = 0; k < targets.size(); ++k)
        b.outcome(name[static_cast<std::size_t>(i)], action_name(a), targets[k], fraction(w[k], total));
    }
  }
  b.unlisted(rng.chance(1, 2) ? UnlistedPolicy::Fail : UnlistedPolicy::Stay);

  // ---- Controller ----
  const int max_is = robots >= 4 ? std::min(2, o.max_istates) : o.max_istates;
  const int n_is = rng.between(1, max_is);
  const int n_msg = rng.between(0, o.max_messages);
  b.initial(istate_name(0));
  for (int m = 1; m < n_is; ++m) b.istate(istate_name(m));
  for (int c = 0; c < n_msg; ++c) b.message(message_name(c));
  std::vector<int> alive;  // the states rules are written for: the live ones but the dead one
  for (int i : live)
    if (i != dead) alive.push_back(i);
  auto some_state = [&] { return alive[static_cast<std::size_t>(rng.below(static_cast<int>(alive.size())))]; };
  auto obs_of = [&](int i) {  // an observation state i can give, so that rules are relevant
    const auto& xs = observed[static_cast<std::size_t>(i)];
    return xs[static_cast<std::size_t>(rng.below(static_cast<int>(xs.size())))];
  };
  if (n_is >= 2) {
    for (int k = rng.between(1, 3); k-- > 0;) {
      std::string in = rng.chance(1, 3) ? "*" : istate_name(rng.below(n_is));
      b.istate_rule(in, obs_name(obs_of(some_state())), istate_name(rng.below(n_is)), rule_probability(rng));
    }
  }
  if (n_msg >= 1) {
    for (int k = rng.between(1, 3); k-- > 0;)
      b.comm_rule(obs_name(obs_of(some_state())), message_name(rng.below(n_msg)), rule_probability(rng));
  }
  // Act rules: for most states a "progress" rule (one of its observations, the action it lists
  // first), plus a few random rules; the list is shuffled so that the order of rules varies.
  struct ActSpec {
    std::string obs, in;
    std::vector<std::string> needs;
    std::string action;
    Probability p;
  };
  std::vector<ActSpec> act;
  auto act_rule = [&](int i, int action, int needs_none_in_10) {
    std::string in = (n_is >= 2 && rng.chance(1, 2)) ? istate_name(rng.below(n_is)) : "*";
    const int r = rng.below(10);
    const int needed = std::min(n_msg, r < needs_none_in_10 ? 0 : (r < 8 ? 1 : 2));
    std::vector<std::string> needs;
    for (int c : pick_distinct(rng, n_msg, needed)) needs.push_back(message_name(c));
    act.push_back({obs_name(obs_of(i)), in, needs, action_name(action), rule_probability(rng)});
  };
  for (int i : alive)
    if (rng.chance(4, 5)) act_rule(i, listed[static_cast<std::size_t>(i)].front(), 6);
  for (int k = rng.between(1, 3); k-- > 0;) {
    const int i = some_state();
    const auto& acts = listed[static_cast<std::size_t>(i)];
    act_rule(i, rng.chance(3, 4) ? acts[static_cast<std::size_t>(rng.below(static_cast<int>(acts.size())))] : rng.below(n_act), 5);
  }
  for (std::size_t k = act.size(); k > 1; --k) std::swap(act[k - 1], act[static_cast<std::size_t>(rng.below(static_cast<int>(k)))]);
  for (const auto& r : act) b.act_rule(r.obs, r.in, r.needs, r.action, r.p);
  return b.build();
}

// ---- Features ---------------------------------------------------------------------------------

std::string_view feature_name(Feature f) {
  switch (f) {
    case Feature::Robots1: return "1 robot";
    case Feature::Robots2: return "2 robots";
    case Feature::Robots3: return "3 robots";
    case Feature::Robots4: return "4 robots";
    case Feature::InternalState: return "internal state (IState rule, p > 0)";
    case Feature::IStateWildcard: return "IState rule on *";
    case Feature::ActOnInternalState: return "Act rule naming an internal state";
    case Feature::Communication: return "Comm rule, p > 0";
    case Feature::SeveralMessagesNeeded: return "Act rule needing >= 2 messages";
    case Feature::ProbabilisticRule: return "rule with 0 < p < 1";
    case Feature::FallThrough: return "fall-through between matching rules";
    case Feature::NeverFiringRule: return "rule with p = 0";
    case Feature::NothingObserved: return "nothing observed possible";
    case Feature::SharedObservation: return "observation shared by two states";
    case Feature::BranchingTask: return "branching task";
    case Feature::SeveralTerminals: return "several terminals";
    case Feature::ProbabilisticOutcome: return "distribution with >= 2 outcomes";
    case Feature::StayOutcome: return "stay outcome";
    case Feature::SelfOutcome: return "outcome to the state itself";
    case Feature::FailOutcome: return "fail outcome";
    case Feature::NonEdgeOutcome: return "outcome to a non-edge task state";
    case Feature::UnlistedFail: return "unlisted: fail";
    case Feature::UnlistedStay: return "unlisted: stay";
    case Feature::PartialListing: return "action listed in some states only";
    case Feature::DeadState: return "state where no Act rule can fire";
  }
  return "?";
}

const std::vector<Feature>& all_features() {
  static const std::vector<Feature> all = [] {
    std::vector<Feature> v;
    for (int f = static_cast<int>(Feature::Robots1); f <= static_cast<int>(Feature::DeadState); ++f)
      v.push_back(static_cast<Feature>(f));
    return v;
  }();
  return all;
}

std::set<Feature> model_features(const Model& model) {
  std::set<Feature> f;
  auto add = [&](bool yes, Feature x) {
    if (yes) f.insert(x);
  };
  add(model.robots == 1, Feature::Robots1);
  add(model.robots == 2, Feature::Robots2);
  add(model.robots == 3, Feature::Robots3);
  add(model.robots == 4, Feature::Robots4);
  add(model.world.P.unlisted == UnlistedPolicy::Fail, Feature::UnlistedFail);
  add(model.world.P.unlisted == UnlistedPolicy::Stay, Feature::UnlistedStay);
  add(model.task.terminals.size() >= 2, Feature::SeveralTerminals);

  const int n = model.state_count();
  std::vector<int> given_by(static_cast<std::size_t>(model.world.observations.size()), 0);
  std::set<ActionId> listed_somewhere;
  std::vector<std::set<ActionId>> listed(static_cast<std::size_t>(n));
  for (StateId s = 0; s < n; ++s) {
    if (model.task.is_terminal(s)) continue;
    add(model.task.children[static_cast<std::size_t>(s)].size() >= 2, Feature::BranchingTask);
    mpq_class sum = 0;
    for (const auto& w : model.world.O.of(s)) {
      sum += w.p.exact();
      if (!w.p.is_zero()) ++given_by[static_cast<std::size_t>(w.obs)];
    }
    add(sum < 1, Feature::NothingObserved);
    for (const auto& e : model.world.P.by_state[static_cast<std::size_t>(s)]) {
      listed[static_cast<std::size_t>(s)].insert(e.action);
      listed_somewhere.insert(e.action);
      add(e.outcomes.size() >= 2, Feature::ProbabilisticOutcome);
      for (const auto& o : e.outcomes) {
        add(o.kind == Outcome::Kind::Stay, Feature::StayOutcome);
        add(o.kind == Outcome::Kind::Fail, Feature::FailOutcome);
        add(o.kind == Outcome::Kind::Task && o.target == s, Feature::SelfOutcome);
        add(o.kind == Outcome::Kind::Task && o.target != s && !model.task.is_edge(s, o.target), Feature::NonEdgeOutcome);
      }
    }
  }
  for (int c : given_by) add(c >= 2, Feature::SharedObservation);
  for (StateId s = 0; s < n; ++s) {
    if (model.task.is_terminal(s)) continue;
    for (ActionId a : listed_somewhere) add(!listed[static_cast<std::size_t>(s)].count(a), Feature::PartialListing);
  }

  if (!model.controller) return f;
  const Controller& c = *model.controller;
  auto probabilistic = [](const Probability& p) { return !p.is_zero() && !p.is_one(); };
  auto compatible = [](IStateId a, IStateId b) { return a == kAnyIState || b == kAnyIState || a == b; };
  for (std::size_t i = 0; i < c.istate.size(); ++i) {
    const auto& r = c.istate[i];
    add(!r.p.is_zero(), Feature::InternalState);
    add(r.in == kAnyIState, Feature::IStateWildcard);
    add(probabilistic(r.p), Feature::ProbabilisticRule);
    add(r.p.is_zero(), Feature::NeverFiringRule);
    for (std::size_t j = i + 1; j < c.istate.size(); ++j)
      add(probabilistic(r.p) && !c.istate[j].p.is_zero() && r.on == c.istate[j].on && compatible(r.in, c.istate[j].in),
          Feature::FallThrough);
  }
  for (std::size_t i = 0; i < c.comm.size(); ++i) {
    const auto& r = c.comm[i];
    add(!r.p.is_zero(), Feature::Communication);
    add(probabilistic(r.p), Feature::ProbabilisticRule);
    add(r.p.is_zero(), Feature::NeverFiringRule);
    for (std::size_t j = i + 1; j < c.comm.size(); ++j)
      add(probabilistic(r.p) && !c.comm[j].p.is_zero() && r.on == c.comm[j].on, Feature::FallThrough);
  }
  for (std::size_t i = 0; i < c.act.size(); ++i) {
    const auto& r = c.act[i];
    add(r.in != kAnyIState, Feature::ActOnInternalState);
    add(r.needs.size() >= 2, Feature::SeveralMessagesNeeded);
    add(probabilistic(r.p), Feature::ProbabilisticRule);
    add(r.p.is_zero(), Feature::NeverFiringRule);
    for (std::size_t j = i + 1; j < c.act.size(); ++j)
      add(probabilistic(r.p) && !c.act[j].p.is_zero() && r.on == c.act[j].on && compatible(r.in, c.act[j].in),
          Feature::FallThrough);
  }
  for (StateId s = 0; s < n; ++s) {
    if (model.task.is_terminal(s)) continue;
    bool can_fire = false;
    for (const auto& w : model.world.O.of(s))
      for (const auto& r : c.act)
        if (!w.p.is_zero() && !r.p.is_zero() && r.on == w.obs) can_fire = true;
    add(!can_fire, Feature::DeadState);
  }
  return f;
}

}  // namespace mrsc::test
