// Properties by brute force: the system states (s, m_1..m_N) and each round's courses come from
// round_distribution; a course's moments are read off the task states it reached, in DAG order.
#include "support/BruteForceProperties.hpp"

#include "mrsc/model/Errors.hpp"
#include "support/RationalSystems.hpp"

#include <algorithm>
#include <deque>
#include <map>

namespace mrsc::test {
namespace {

// One way a round can go, as the moments it makes (docs/exact-analysis.md, "Moments"): the task
// states entered in the middle of the round in the order s_cur took them, then how it ends.
struct Course {
  std::vector<StateId> mids;
  RoundEnd::Kind end = RoundEnd::Kind::Continue;
  StateId end_task = -1;  // Success: the terminal state; Failure: s_cur when it failed
  std::size_t next = 0;   // Continue: the system state the next round starts from
  mpq_class p;
  std::uint64_t sent = 0;  // Cr of the round: its moments (and the next round start) see it
};

struct Moment {
  enum class Kind { Start, Mid, Success, Failure };
  Kind kind = Kind::Start;
  StateId task = -1;
  const std::vector<IStateId>* robots = nullptr;  // the internal states at the start of the round
  bool first = false;                              // the trial's first moment
  bool stuck = false;                              // no continuation of the trial from here ends
  std::uint64_t sent = 0;  // the messages sent in the latest round whose step 3 came before this moment
};

bool holds(const StateFormula& f, const Moment& m) {
  using K = StateFormula::Kind;
  switch (f.kind) {
    case K::True: return true;
    case K::False: return false;
    case K::Success: return m.kind == Moment::Kind::Success;
    case K::Failure: return m.kind == Moment::Kind::Failure;
    case K::Stuck: return m.stuck;
    case K::Init: return m.first;
    case K::TaskState: return m.task == f.id;
    case K::Count: {
      long long c = 0;
      for (IStateId r : *m.robots) c += r == f.id ? 1 : 0;
      return compare(c, f.cmp, f.count);
    }
    case K::Sent: return (m.sent >> f.id & 1u) != 0;
    case K::Not: return !holds(f.args[0], m);
    case K::And:
      for (const auto& a : f.args)
        if (!holds(a, m)) return false;
      return true;
    case K::Or:
      for (const auto& a : f.args)
        if (holds(a, m)) return true;
      return false;
    case K::Implies: return !holds(f.args[0], m) || holds(f.args[1], m);
  }
  return false;
}

// Kahn's algorithm: a rank that orders the states of any path of the task DAG along the path.
std::vector<int> dag_rank(const Model& model) {
  const auto n = static_cast<std::size_t>(model.state_count());
  std::vector<int> indegree(n, 0), rank(n, -1);
  for (const auto& e : model.task.edges) ++indegree[static_cast<std::size_t>(e.to)];
  std::deque<StateId> ready;
  for (std::size_t s = 0; s < n; ++s)
    if (indegree[s] == 0) ready.push_back(static_cast<StateId>(s));
  int next = 0;
  while (!ready.empty()) {
    StateId s = ready.front();
    ready.pop_front();
    rank[static_cast<std::size_t>(s)] = next++;
    for (StateId t : model.task.children[static_cast<std::size_t>(s)])
      if (--indegree[static_cast<std::size_t>(t)] == 0) ready.push_back(t);
  }
  return rank;
}

// A round start is a system state together with what the previous round sent (sent(c) looks at it).
struct Explored {
  std::vector<SystemState> states;
  std::vector<std::uint64_t> sent;  // per round start: Cr of the round before (0 at the first)
  std::vector<std::vector<Course>> rounds;
  std::vector<char> can_end;
  std::size_t start = 0;
};

Explored explore(const Model& model, const BruteForceOptions& options) {
  Explored ex;
  const std::vector<int> rank = dag_rank(model);
  std::map<std::pair<SystemState, std::uint64_t>, std::size_t> index;
  SystemState initial{model.task.start, std::vector<IStateId>(static_cast<std::size_t>(model.robots), model.controller->initial), {}};
  index[{initial, 0}] = 0;
  ex.states.push_back(initial);
  ex.sent.push_back(0);
  for (std::size_t k = 0; k < ex.states.size(); ++k) {
    const SystemState sigma = ex.states[k];
    std::vector<Course> round;
    for (const auto& [e, p] : round_distribution(model, sigma, options)) {
      Course c;
      c.p = p;
      c.end = e.kind;
      c.sent = e.sent;
      for (StateId t = 0; t < model.state_count(); ++t)
        if (e.reached[static_cast<std::size_t>(t)] && t != sigma.task) c.mids.push_back(t);
      std::sort(c.mids.begin(), c.mids.end(), [&](StateId a, StateId b) { return rank[static_cast<std::size_t>(a)] < rank[static_cast<std::size_t>(b)]; });
      if (e.kind == RoundEnd::Kind::Success) {
        c.end_task = e.next.task;  // the terminal state: the last one reached, where the trial ends
        c.mids.pop_back();
      } else if (e.kind == RoundEnd::Kind::Failure) {
        c.end_task = c.mids.empty() ? sigma.task : c.mids.back();
      } else {
        auto [it, fresh] = index.try_emplace({e.next, e.sent}, ex.states.size());
        if (fresh) {
          if (ex.states.size() >= options.max_states) throw LimitError("brute force: too many system states");
          ex.states.push_back(e.next);
          ex.sent.push_back(e.sent);
        }
        c.next = it->second;
      }
      round.push_back(std::move(c));
    }
    ex.rounds.push_back(std::move(round));
  }
  // can_end: some course ends, or goes on to a state that can end (a fixed point, found by sweeps).
  ex.can_end.assign(ex.states.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t s = 0; s < ex.states.size(); ++s) {
      if (ex.can_end[s]) continue;
      for (const auto& c : ex.rounds[s])
        if (c.end != RoundEnd::Kind::Continue || ex.can_end[c.next]) {
          ex.can_end[s] = 1, changed = true;
          break;
        }
    }
  }
  return ex;
}

// A mid-round moment after the first d + 1 states of course c is stuck when every course of the
// round that passes through the same states continues into a state that cannot end.
bool mid_stuck(const Explored& ex, std::size_t s, const Course& c, std::size_t d) {
  for (const auto& o : ex.rounds[s]) {
    if (o.mids.size() < d + 1 || !std::equal(c.mids.begin(), c.mids.begin() + static_cast<long>(d) + 1, o.mids.begin())) continue;
    if (o.end != RoundEnd::Kind::Continue || ex.can_end[o.next]) return false;
  }
  return true;
}

Moment start_moment(const Explored& ex, std::size_t s, bool first) {
  return Moment{Moment::Kind::Start, ex.states[s].task, &ex.states[s].robots, first, !ex.can_end[s], ex.sent[s]};
}

// What a course does for `left U right` after its round start satisfied left and not right: decided
// (0 or 1) inside the round, or handed on to the next round start (nullopt).
std::optional<int> walk(const Explored& ex, std::size_t s, const Course& c, const StateFormula& left, const StateFormula& right) {
  const auto* robots = &ex.states[s].robots;
  for (std::size_t d = 0; d < c.mids.size(); ++d) {
    Moment m{Moment::Kind::Mid, c.mids[d], robots, false, mid_stuck(ex, s, c, d), c.sent};
    if (holds(right, m)) return 1;
    if (!holds(left, m)) return 0;
  }
  if (c.end == RoundEnd::Kind::Continue) return std::nullopt;
  Moment e{c.end == RoundEnd::Kind::Success ? Moment::Kind::Success : Moment::Kind::Failure, c.end_task, robots, false, false, c.sent};
  return holds(right, e) ? 1 : 0;  // an end repeats for ever: right now or never
}

// One round start's value for `left U right` given the values of the next round starts.
mpq_class step(const Explored& ex, std::size_t s, bool first, const StateFormula& left, const StateFormula& right,
               const std::vector<mpq_class>& next_value) {
  Moment m = start_moment(ex, s, first);
  if (holds(right, m)) return 1;
  if (!holds(left, m)) return 0;
  mpq_class v = 0;
  for (const auto& c : ex.rounds[s]) {
    auto w = walk(ex, s, c, left, right);
    v += c.p * (w ? mpq_class(*w) : next_value[c.next]);
  }
  return v;
}

mpq_class until(const Explored& ex, const StateFormula& left, const StateFormula& right, std::optional<long long> bound,
                std::size_t max_unknowns) {
  const std::size_t n = ex.states.size();
  if (bound) {
    // y_j: the value at a round start with j rounds still allowed; its round's moments take one.
    std::vector<mpq_class> y(n);
    for (std::size_t s = 0; s < n; ++s) y[s] = holds(right, start_moment(ex, s, false)) ? 1 : 0;
    if (*bound == 0) return holds(right, start_moment(ex, ex.start, true)) ? 1 : 0;
    for (long long j = 1; j < *bound; ++j) {
      std::vector<mpq_class> z(n);
      for (std::size_t s = 0; s < n; ++s) z[s] = step(ex, s, false, left, right, y);
      y = std::move(z);
    }
    return step(ex, ex.start, true, left, right, y);
  }
  Rows Q(n);
  std::vector<mpq_class> b(n);
  for (std::size_t s = 0; s < n; ++s) {
    Moment m = start_moment(ex, s, false);
    if (holds(right, m)) {
      b[s] = 1;
      continue;
    }
    if (!holds(left, m)) continue;
    for (const auto& c : ex.rounds[s]) {
      auto w = walk(ex, s, c, left, right);
      if (w) b[s] += c.p * *w;
      else Q[s][c.next] += c.p;
    }
  }
  return step(ex, ex.start, true, left, right, least_fixed_point(Q, b, max_unknowns));
}

// Expected rounds until the first moment where target holds, when that moment comes with probability 1.
std::optional<mpq_class> rounds(const Explored& ex, const StateFormula& target, std::size_t max_unknowns) {
  StateFormula yes;
  yes.kind = StateFormula::Kind::True;
  if (until(ex, yes, target, std::nullopt, max_unknowns) != 1) return std::nullopt;
  const std::size_t n = ex.states.size();
  Rows Q(n);
  std::vector<mpq_class> b(n);
  for (std::size_t s = 0; s < n; ++s) {
    if (holds(target, start_moment(ex, s, false))) continue;
    b[s] = 1;  // this round
    for (const auto& c : ex.rounds[s])
      if (!walk(ex, s, c, yes, target)) Q[s][c.next] += c.p;  // no target in the round: later rounds count too
  }
  if (holds(target, start_moment(ex, ex.start, true))) return mpq_class(0);
  // Only the states the trial can be in before the target count; every one of them reaches it surely.
  std::vector<char> keep(n, 0);
  std::deque<std::size_t> work{ex.start};
  keep[ex.start] = 1;
  while (!work.empty()) {
    std::size_t s = work.front();
    work.pop_front();
    for (const auto& [j, p] : Q[s])
      if (!keep[j]) keep[j] = 1, work.push_back(j);
  }
  for (std::size_t s = 0; s < n; ++s)
    if (!keep[s]) Q[s].clear(), b[s] = 0;
  std::vector<mpq_class> z = least_fixed_point(Q, b, max_unknowns);
  mpq_class v = 1;
  for (const auto& c : ex.rounds[ex.start])
    if (!walk(ex, ex.start, c, yes, target)) v += c.p * z[c.next];
  return v;
}

}  // namespace

namespace {

std::optional<mpq_class> evaluate(const Model& model, const Explored* ex, const Property& property, const BruteForceOptions& options) {
  const PathFormula& f = property.path;
  if (!ex) {
    // The start is terminal: the trial has succeeded in zero rounds, and that one moment lasts.
    const std::vector<IStateId> robots(static_cast<std::size_t>(model.robots), model.controller->initial);
    Moment m{Moment::Kind::Success, model.task.start, &robots, true, false};
    if (property.op == Property::Operator::Rounds) return holds(f.right, m) ? std::optional<mpq_class>(0) : std::nullopt;
    return mpq_class(holds(f.right, m) ? 1 : 0);  // F right, G right and left U right alike
  }
  if (property.op == Property::Operator::Rounds) return rounds(*ex, f.right, options.max_unknowns);
  StateFormula yes;
  yes.kind = StateFormula::Kind::True;
  if (property.condition) {
    // P(F phi | F psi) by complements: P(F phi and F psi) = 1 - P(G !phi) - P(G !psi) + P(G (!phi & !psi)),
    // each P(G x) = 1 - P(F !x) from this file's own least fixed points (the engine adds and subtracts F's).
    auto never = [&](std::vector<StateFormula> xs) -> mpq_class {  // not auto: a GMP expression would dangle  // P(G (!x1 & !x2 ...)) = 1 - P(F (x1 | x2 ...))
      StateFormula any;
      any.kind = StateFormula::Kind::Or;
      any.args = std::move(xs);
      return 1 - until(*ex, yes, any, std::nullopt, options.max_unknowns);
    };
    const mpq_class p_psi = 1 - never({*property.condition});
    if (sgn(p_psi) == 0) throw AnalysisError("brute force: the condition has probability 0");
    mpq_class joint = 1 - never({f.right}) - never({*property.condition}) + never({f.right, *property.condition});
    return mpq_class(joint / p_psi);
  }
  switch (f.kind) {
    case PathFormula::Kind::Finally: return until(*ex, yes, f.right, f.rounds, options.max_unknowns);
    case PathFormula::Kind::Until: return until(*ex, f.left, f.right, f.rounds, options.max_unknowns);
    case PathFormula::Kind::Globally: {
      StateFormula bad;
      bad.kind = StateFormula::Kind::Not;
      bad.args.push_back(f.right);
      return 1 - until(*ex, yes, bad, f.rounds, options.max_unknowns);
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::optional<mpq_class>> brute_force_properties(const Model& model, const std::vector<Property>& properties,
                                                             const BruteForceOptions& options) {
  if (!model.controller) throw InputError("brute force: the model has no controller");
  std::optional<Explored> ex;
  if (!model.task.is_terminal(model.task.start)) ex = explore(model, options);
  std::vector<std::optional<mpq_class>> out;
  for (const auto& p : properties) out.push_back(evaluate(model, ex ? &*ex : nullptr, p, options));
  return out;
}

std::optional<mpq_class> brute_force_property(const Model& model, const Property& property, const BruteForceOptions& options) {
  return brute_force_properties(model, {property}, options)[0];
}

}  // namespace mrsc::test
