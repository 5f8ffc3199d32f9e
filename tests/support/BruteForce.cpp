// The brute-force evaluator: one round enumerated literally from docs/semantics.md, robot by robot,
// then the chain over (s, m_1..m_N, roles) solved by dense rational Gaussian elimination. It shares
// no engine code: only the world functions O and P (lib/world), which every engine reads.
#include "support/BruteForce.hpp"

#include "mrsc/model/Errors.hpp"
#include "support/RationalSystems.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>

namespace mrsc::test {
namespace {

template <class T>
using Dist = std::map<T, mpq_class>;

// One possible result of a draw and its probability (always > 0: impossible branches are left out).
template <class T>
struct Choice {
  T what;
  mpq_class p;
};

// Counts enumerated branches so that a model too large for brute force is refused, not run for hours.
class Budget {
public:
  Budget(std::size_t limit, const char* what) : limit_(limit), what_(what) {}
  void spend(std::size_t n = 1) {
    used_ += n;
    if (used_ > limit_)
      throw LimitError(std::string("brute force: more than ") + std::to_string(limit_) + " " + what_ +
                       "; the model is too large for the brute-force evaluator");
  }

private:
  std::size_t used_ = 0, limit_;
  const char* what_;
};

// ---- Input checks: only models whose distributions are exact can be evaluated exactly -----------

void check_model(const Model& model) {
  if (!model.controller) throw InputError("brute force: the model has no controller");
  if (model.robots < 1) throw InputError("brute force: robots must be at least 1");
  const Controller& c = *model.controller;
  const int n = model.state_count();
  const auto nn = static_cast<std::size_t>(n);
  const TaskDag& task = model.task;
  if (task.start < 0 || task.start >= n) throw InputError("brute force: the start state is not a task state");
  if (task.terminal.size() != nn || task.children.size() != nn)
    throw InputError("brute force: task.finalize() was not called");
  if (model.world.O.by_state.size() != nn || model.world.P.by_state.size() != nn)
    throw InputError("brute force: world.O / world.P must have one entry per task state");
  // A stateless controller may declare no internal state at all; then m₀ is just a label.
  if (c.istates.size() > 0 && (c.initial < 0 || c.initial >= c.istates.size()))
    throw InputError("brute force: the controller's initial internal state is not one of its states");
  if (c.messages.size() > kMaxMessages) throw InputError("brute force: more than 64 messages");
  for (StateId s = 0; s < n; ++s) {
    if (task.is_terminal(s)) continue;
    mpq_class sum = 0;
    for (const auto& w : model.world.O.of(s)) {
      if (sgn(w.p.exact()) < 0 || w.p.exact() > 1)
        throw InputError("brute force: an observation probability of " + model.state_name(s) + " is outside [0, 1]");
      sum += w.p.exact();
    }
    if (sum > 1) throw InputError("brute force: the observation probabilities of " + model.state_name(s) + " sum above 1");
    for (const auto& effect : model.world.P.by_state.at(static_cast<std::size_t>(s))) {
      mpq_class total = 0;
      for (const auto& o : effect.outcomes) {
        if (sgn(o.p.exact()) < 0) throw InputError("brute force: a negative outcome probability");
        if (o.kind == Outcome::Kind::Task && (o.target < 0 || o.target >= n))
          throw InputError("brute force: an outcome target is not a task state");
        total += o.p.exact();
      }
      if (total != 1)
        throw InputError("brute force: an outcome distribution of " + model.state_name(s) + " does not sum to exactly 1");
    }
  }
  auto check_p = [](const Probability& p) {
    if (sgn(p.exact()) < 0 || p.exact() > 1) throw InputError("brute force: a rule probability is outside [0, 1]");
  };
  auto check_m = [&](IStateId m, bool star_ok) {
    if ((m == kAnyIState && star_ok) || (m >= 0 && m < c.istates.size())) return;
    throw InputError("brute force: a rule names an unknown internal state");
  };
  for (const auto& r : c.istate) check_p(r.p), check_m(r.in, true), check_m(r.to, false);
  for (const auto& r : c.comm) {
    check_p(r.p);
    if (r.send < 0 || r.send >= c.messages.size()) throw InputError("brute force: a Comm rule sends an unknown message");
  }
  for (const auto& r : c.act) {
    check_p(r.p), check_m(r.in, true);
    for (MessageId m : r.needs)
      if (m < 0 || m >= c.messages.size()) throw InputError("brute force: an Act rule needs an unknown message");
  }
}

// ---- "Ordered rules with fall-through" ----------------------------------------------------------

// The matching rules are taken in file order; rule i fires with p_i ∏_{j<i} (1 − p_j); the default
// (nullopt) happens with ∏_j (1 − p_j). The result is the index of the rule that fires.
template <class Rule, class Matches>
std::vector<Choice<std::optional<std::size_t>>> fall_through(const std::vector<Rule>& rules, Matches matches) {
  std::vector<Choice<std::optional<std::size_t>>> out;
  mpq_class none_fired_yet = 1;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    if (!matches(rules[i])) continue;
    mpq_class fires = none_fired_yet * rules[i].p.exact();
    if (sgn(fires) > 0) out.push_back({i, fires});
    none_fired_yet *= 1 - rules[i].p.exact();
  }
  if (sgn(none_fired_yet) > 0) out.push_back({std::nullopt, none_fired_yet});
  return out;
}

// ---- Steps 1-3, one robot (the robots draw independently of each other) --------------------------

// What one robot has drawn after step 3.
struct RobotDraw {
  std::optional<ObsId> obs;       // step 1; nullopt is ⊥
  IStateId m = 0;                 // its internal state after step 2
  std::optional<MessageId> sent;  // step 3; nullopt: sends nothing
  friend auto operator<=>(const RobotDraw&, const RobotDraw&) = default;
};

// The role counts of a tuple of robots' roles.
std::vector<std::uint32_t> role_counts(const WorldFunctions& world, const std::vector<RoleId>& roles) {
  std::vector<std::uint32_t> n(static_cast<std::size_t>(world.role_count()), 0);
  for (RoleId r : roles) ++n.at(static_cast<std::size_t>(r));
  return n;
}

// Step 1. Observe: x with probability O(s, x) (for this robot's role, given everyone's roles); ⊥
// with the remaining probability 1 − Σₓ O(s, x).
std::vector<Choice<std::optional<ObsId>>> observe(const WorldFunctions& world, StateId s, const std::vector<std::uint32_t>& roles,
                                                  RoleId own) {
  std::vector<ObservationChance<Probability>> chances;
  world.observe(s, roles.data(), own, chances);
  std::vector<Choice<std::optional<ObsId>>> out;
  mpq_class nothing = 1;
  for (const auto& w : chances) {
    if (sgn(w.p.exact()) < 0 || w.p.exact() > 1) throw InputError("brute force: an observation probability is outside [0, 1]");
    nothing -= w.p.exact();
    if (sgn(w.p.exact()) > 0) out.push_back({w.obs, w.p.exact()});
  }
  if (sgn(nothing) < 0) throw InputError("brute force: the observation probabilities of a state sum above 1");
  if (sgn(nothing) > 0) out.push_back({std::nullopt, nothing});
  return out;
}

// Steps 1, 2 and 3 for one robot with internal state m_r and role `own` in task state s.
std::vector<Choice<RobotDraw>> draw_robot(const Model& model, const WorldFunctions& world, StateId s,
                                          const std::vector<std::uint32_t>& roles, RoleId own, IStateId m_r) {
  const Controller& c = *model.controller;
  Dist<RobotDraw> merged;  // equal draws reached by different branches are one event: add them
  for (const auto& [x, px] : observe(world, s, roles, own)) {
    // Step 2: IState(m, x, m') matches when x = x_r and (m = m_r or m = *); ⊥ matches nothing.
    auto update = fall_through(c.istate, [&](const IStateRule& r) {
      return x && r.on == *x && (r.in == kAnyIState || r.in == m_r);
    });
    for (const auto& [fired, pu] : update) {
      IStateId m_after = fired ? c.istate[*fired].to : m_r;  // none fires: m_r is kept
      // Step 3: Comm(x, c) matches when x = x_r; it does not look at the internal state.
      auto comm = fall_through(c.comm, [&](const CommRule& r) { return x && r.on == *x; });
      for (const auto& [sent, pc] : comm) {
        std::optional<MessageId> message;
        if (sent) message = c.comm[*sent].send;
        merged[RobotDraw{x, m_after, message}] += px * pu * pc;
      }
    }
  }
  std::vector<Choice<RobotDraw>> out;
  for (const auto& [d, p] : merged) out.push_back({d, p});
  return out;
}

// Every combination of one choice per robot, with the product of the robots' probabilities.
template <class T, class Visit>
void for_each_combination(const std::vector<std::vector<Choice<T>>>& per_robot, std::size_t r,
                          std::vector<T>& picked, const mpq_class& p, Visit& visit) {
  if (r == per_robot.size()) {
    visit(picked, p);
    return;
  }
  for (const auto& choice : per_robot[r]) {
    picked.push_back(choice.what);
    for_each_combination(per_robot, r + 1, picked, p * choice.p, visit);
    picked.pop_back();
  }
}

// ---- Step 4 -----------------------------------------------------------------------------------

// After step 4 the rest of the round reads only each robot's internal state and action.
struct AfterAct {
  std::vector<IStateId> m;                    // the internal states of step 2
  std::vector<std::optional<ActionId>> act;   // nullopt: a competency action (changes nothing)
  std::uint64_t sent = 0;                     // Cr, as a bit set over message ids
  friend auto operator<=>(const AfterAct&, const AfterAct&) = default;
};

// Step 4 for one robot: Act(x, m, {c...}, a) matches when x = x_r, m is its state after step 2 or *,
// and every listed message is in Cr.
std::vector<Choice<std::optional<ActionId>>> act_robot(const Model& model, const RobotDraw& d,
                                                       std::uint64_t received) {
  const Controller& c = *model.controller;
  auto act = fall_through(c.act, [&](const ActRule& r) {
    if (!d.obs || r.on != *d.obs) return false;
    if (r.in != kAnyIState && r.in != d.m) return false;
    for (MessageId needed : r.needs)
      if (!(received & (std::uint64_t{1} << needed))) return false;
    return true;
  });
  std::vector<Choice<std::optional<ActionId>>> out;
  for (const auto& [fired, p] : act) {
    std::optional<ActionId> a;
    if (fired) a = c.act[*fired].action;
    out.push_back({a, p});
  }
  return out;
}

// ---- Step 5 -----------------------------------------------------------------------------------

// P(s_cur, a, ·) for a robot of role `own`, given everyone's current roles: the world's outcomes
// with the task's verdict (a task state entered, stay, failure) and the robot's new role.
using Outcome5 = ActionOutcome<Probability>;
std::vector<Choice<Outcome5>> outcomes(const WorldFunctions& world, StateId s_cur, const std::vector<std::uint32_t>& roles, RoleId own,
                                       ActionId a) {
  std::vector<Outcome5> listed;
  world.apply(s_cur, roles.data(), own, a, listed);
  std::vector<Choice<Outcome5>> out;
  mpq_class total = 0;
  for (const auto& o : listed) {
    if (sgn(o.p.exact()) < 0) throw InputError("brute force: a negative outcome probability");
    total += o.p.exact();
    if (sgn(o.p.exact()) > 0) out.push_back({o, o.p.exact()});
  }
  if (total != 1) throw InputError("brute force: an outcome distribution does not sum to exactly 1");
  return out;
}

struct ApplyContext {
  const Model& model;
  const WorldFunctions& world;
  const std::vector<int>& order;          // the acting robots in the drawn order
  const std::vector<std::optional<ActionId>>& act;  // by robot
  const std::vector<IStateId>& m_after;   // for step 6
  std::uint64_t sent;                     // Cr
  Dist<RoundEnd>& out;
  Budget& budget;
};

// Applies the actions of order[i..] from s_cur with the robots' current roles; `reached` marks the
// values s_cur has taken this round.
void apply_from(ApplyContext& ctx, std::size_t i, StateId s_cur, std::vector<RoleId>& roles, std::vector<char>& reached,
                const mpq_class& p) {
  ctx.budget.spend();
  if (i == ctx.order.size()) {
    // Step 6: the next round starts from s_cur with the internal states of step 2 and the roles now.
    // A task-graph world has no roles to record (SystemState::roles stays empty).
    ctx.out[RoundEnd{RoundEnd::Kind::Continue, SystemState{s_cur, ctx.m_after, ctx.world.roles_matter() ? roles : std::vector<RoleId>{}}, reached, ctx.sent}] += p;
    return;
  }
  const int robot = ctx.order[i];
  const RoleId own = roles[static_cast<std::size_t>(robot)];
  const auto counts = role_counts(ctx.world, roles);
  using K = Outcome5::Kind;
  for (const auto& [o, po] : outcomes(ctx.world, s_cur, counts, own, *ctx.act[static_cast<std::size_t>(robot)])) {
    const mpq_class q = p * po;
    roles[static_cast<std::size_t>(robot)] = o.role;
    switch (o.kind) {
      case K::Stay: apply_from(ctx, i + 1, s_cur, roles, reached, q); break;  // the task state does not change
      case K::Failure: ctx.out[RoundEnd{RoundEnd::Kind::Failure, SystemState{}, reached, ctx.sent}] += q; break;
      case K::Success:
      case K::Move: {
        const StateId t = o.task;
        if (!ctx.model.task.is_edge(s_cur, t)) throw InputError("brute force: the world moved the task along a non-edge");
        const char before = reached[static_cast<std::size_t>(t)];
        reached[static_cast<std::size_t>(t)] = 1;  // s_cur ← t: t is reached
        if (o.kind == K::Success) {
          if (!ctx.model.task.is_terminal(t)) throw InputError("brute force: success in a non-terminal state");
          ctx.out[RoundEnd{RoundEnd::Kind::Success, SystemState{t, {}, {}}, reached, ctx.sent}] += q;  // rest discarded
        } else {
          apply_from(ctx, i + 1, t, roles, reached, q);
        }
        reached[static_cast<std::size_t>(t)] = before;
        break;
      }
    }
    roles[static_cast<std::size_t>(robot)] = own;
  }
}

// Step 5 for one result of step 4: every order of the k acting robots with probability 1/k!, and
// every outcome draw along the order.
void apply(const Model& model, const WorldFunctions& world, const AfterAct& acted, const std::vector<RoleId>& roles, const mpq_class& p,
           StateId s, Dist<RoundEnd>& out, Budget& budget) {
  std::vector<int> acting;  // robot indices, sorted, so next_permutation visits all k! orders once
  for (std::size_t r = 0; r < acted.act.size(); ++r)
    if (acted.act[r]) acting.push_back(static_cast<int>(r));
  mpz_class orders = 1;
  for (std::size_t k = 2; k <= acting.size(); ++k) orders *= static_cast<unsigned long>(k);
  const mpq_class p_order = p / mpq_class(orders);
  do {
    std::vector<char> reached(static_cast<std::size_t>(model.state_count()), 0);
    reached[static_cast<std::size_t>(s)] = 1;  // s_cur = s at the start of step 5
    std::vector<RoleId> now = roles;
    ApplyContext ctx{model, world, acting, acted.act, acted.m, acted.sent, out, budget};
    apply_from(ctx, 0, s, now, reached, p_order);
  } while (std::next_permutation(acting.begin(), acting.end()));
}

// Topological rank of every task state (E_T is a DAG); InputError on a cycle.
std::vector<int> topological_rank(const Model& model) {
  const auto n = static_cast<std::size_t>(model.state_count());
  std::vector<int> indegree(n, 0), rank(n, -1);
  for (const auto& e : model.task.edges) ++indegree.at(static_cast<std::size_t>(e.to));
  std::deque<StateId> ready;
  for (std::size_t s = 0; s < n; ++s)
    if (indegree[s] == 0) ready.push_back(static_cast<StateId>(s));
  int next = 0;
  while (!ready.empty()) {
    StateId s = ready.front();
    ready.pop_front();
    rank[static_cast<std::size_t>(s)] = next++;
    for (StateId t : model.task.children.at(static_cast<std::size_t>(s)))
      if (--indegree[static_cast<std::size_t>(t)] == 0) ready.push_back(t);
  }
  if (next != static_cast<int>(n)) throw InputError("brute force: the task graph has a cycle");
  return rank;
}

// The task edges one round took: s_cur moves along edges only, so the states it took, in
// topological order, are the round's path; consecutive ones are the edges (indices into E_T).
std::vector<std::size_t> edges_taken(const Model& model, const std::vector<int>& rank, const RoundEnd& end) {
  std::vector<StateId> path;
  for (std::size_t u = 0; u < end.reached.size(); ++u)
    if (end.reached[u]) path.push_back(static_cast<StateId>(u));
  std::sort(path.begin(), path.end(), [&](StateId a, StateId b) { return rank[static_cast<std::size_t>(a)] < rank[static_cast<std::size_t>(b)]; });
  std::vector<std::size_t> out;
  for (std::size_t k = 1; k < path.size(); ++k) {
    std::size_t e = 0;
    while (e < model.task.edges.size() && !(model.task.edges[e].from == path[k - 1] && model.task.edges[e].to == path[k])) ++e;
    if (e == model.task.edges.size()) throw InputError("brute force: the states a round took are not a path of the task");
    out.push_back(e);
  }
  return out;
}

// P(the trial takes edge e), as reach: the least fixed point of "take e this round, or continue
// without taking it and take it later".
std::vector<mpq_class> edge_flows(const Model& model, const std::vector<int>& rank,
                                  const std::map<SystemState, std::map<RoundEnd, mpq_class>>& explored,
                                  const std::vector<SystemState>& states, const std::map<SystemState, std::size_t>& index,
                                  std::size_t start, std::size_t lim) {
  const std::size_t n = states.size(), n_edges = model.task.edges.size();
  std::vector<Rows> Q_not(n_edges, Rows(n));
  std::vector<std::vector<mpq_class>> take1(n_edges, std::vector<mpq_class>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& [end, p] : explored.at(states[i])) {
      const std::vector<std::size_t> taken = edges_taken(model, rank, end);
      for (std::size_t e = 0; e < n_edges; ++e) {
        if (std::find(taken.begin(), taken.end(), e) != taken.end()) take1[e][i] += p;
        else if (end.kind == RoundEnd::Kind::Continue) Q_not[e][i][index.at(end.next)] += p;
      }
    }
  std::vector<mpq_class> out;
  for (std::size_t e = 0; e < n_edges; ++e) out.push_back(least_fixed_point(Q_not[e], take1[e], lim)[start]);
  return out;
}

}  // namespace

std::map<RoundEnd, mpq_class> round_distribution(const Model& model, const SystemState& from,
                                                 const BruteForceOptions& options) {
  check_model(model);
  if (from.task < 0 || from.task >= model.state_count() || model.task.is_terminal(from.task))
    throw InputError("brute force: a round starts from a non-terminal task state");
  if (from.robots.size() != static_cast<std::size_t>(model.robots))
    throw InputError("brute force: the system state must give one internal state per robot");
  const auto world = make_world(model);
  std::vector<RoleId> roles = from.roles;
  if (roles.empty()) roles.assign(from.robots.size(), 0);  // a task-graph world: one role
  if (roles.size() != from.robots.size()) throw InputError("brute force: the system state must give one role per robot");
  const std::vector<std::uint32_t> counts = role_counts(*world, roles);
  const StateId s = from.task;
  Budget budget(options.max_branches, "branches in one round");

  // Steps 1-3, robot by robot.
  std::vector<std::vector<Choice<RobotDraw>>> draws;
  std::size_t combinations = 1;
  for (std::size_t r = 0; r < from.robots.size(); ++r) {
    draws.push_back(draw_robot(model, *world, s, counts, roles[r], from.robots[r]));
    combinations *= std::max<std::size_t>(draws.back().size(), 1);
    if (combinations > options.max_branches)  // refuse before enumerating anything
      throw LimitError("brute force: more than " + std::to_string(options.max_branches) +
                       " combinations of the robots' draws in one round; the model is too large");
  }

  // Cr, then step 4, robot by robot, for every combination of the robots' draws.
  Dist<AfterAct> acted;
  std::vector<RobotDraw> picked;
  auto after_step3 = [&](const std::vector<RobotDraw>& robots, const mpq_class& p) {
    budget.spend();
    std::uint64_t received = 0;  // Cr: every message sent this round by any robot, its own included
    for (const auto& d : robots)
      if (d.sent) received |= std::uint64_t{1} << *d.sent;
    std::vector<std::vector<Choice<std::optional<ActionId>>>> acts;
    for (const auto& d : robots) acts.push_back(act_robot(model, d, received));
    std::vector<std::optional<ActionId>> chosen;
    auto after_step4 = [&](const std::vector<std::optional<ActionId>>& a, const mpq_class& q) {
      budget.spend();
      AfterAct key;
      for (const auto& d : robots) key.m.push_back(d.m);
      key.act = a;
      key.sent = received;
      acted[key] += q;
    };
    for_each_combination(acts, 0, chosen, p, after_step4);
  };
  for_each_combination(draws, 0, picked, mpq_class(1), after_step3);

  // Step 5.
  Dist<RoundEnd> out;
  for (const auto& [a, p] : acted) apply(model, *world, a, roles, p, s, out, budget);
  return out;
}

BruteForceResult brute_force(const Model& model, const BruteForceOptions& options) {
  check_model(model);
  if (options.horizon < 0) throw InputError("brute force: the horizon must be at least 0");
  const auto n_task = static_cast<std::size_t>(model.state_count());
  const auto K = static_cast<std::size_t>(options.horizon);
  BruteForceResult res;
  res.terminal.assign(n_task, 0);
  res.reach.assign(n_task, 0);
  const std::vector<int> rank = topological_rank(model);

  // "If the start is terminal, the trial has succeeded in zero rounds."
  // Roles robot by robot: the initial counts, robots numbered role by role (robots are exchangeable).
  SystemState initial{model.task.start, std::vector<IStateId>(static_cast<std::size_t>(model.robots), model.controller->initial), {}};
  if (const auto world = make_world(model); world->roles_matter()) {
    const std::vector<std::uint32_t> n = world->initial_roles();
    for (RoleId r = 0; r < world->role_count(); ++r) initial.roles.insert(initial.roles.end(), n[static_cast<std::size_t>(r)], r);
  }
  if (model.task.is_terminal(initial.task)) {
    res.success = 1;
    res.terminal[static_cast<std::size_t>(initial.task)] = 1;
    res.reach[static_cast<std::size_t>(initial.task)] = 1;
    if (options.edge_flows) res.edge_flow.assign(model.task.edges.size(), mpq_class(0));
    res.success_within.assign(K + 1, mpq_class(1));
    res.failure_within.assign(K + 1, mpq_class(0));
    res.expected_rounds = 0;
    res.expected_rounds_given_success = 0;
    return res;
  }

  // Every system state reachable at the start of a round, and how its round ends.
  std::map<SystemState, std::map<RoundEnd, mpq_class>> explored;
  std::deque<SystemState> frontier{initial};
  explored[initial];
  while (!frontier.empty()) {
    SystemState sigma = frontier.front();
    frontier.pop_front();
    auto round = round_distribution(model, sigma, options);
    for (const auto& [end, p] : round) {
      if (end.kind != RoundEnd::Kind::Continue || explored.count(end.next)) continue;
      if (explored.size() >= options.max_states)
        throw LimitError("brute force: more than " + std::to_string(options.max_states) + " reachable system states");
      explored[end.next];
      frontier.push_back(end.next);
    }
    explored[sigma] = std::move(round);
  }

  // Unknowns in topological order of their task state: Q is then block upper triangular, which keeps
  // the elimination cheap (the order does not change the solution).
  std::vector<SystemState> states;
  for (const auto& [sigma, round] : explored) states.push_back(sigma);
  std::stable_sort(states.begin(), states.end(), [&](const SystemState& a, const SystemState& b) {
    return rank[static_cast<std::size_t>(a.task)] < rank[static_cast<std::size_t>(b.task)];
  });
  std::map<SystemState, std::size_t> index;
  for (std::size_t i = 0; i < states.size(); ++i) index[states[i]] = i;
  const std::size_t n = states.size();
  const std::size_t start = index.at(initial);
  res.system_states = n;

  // One-round quantities.
  Rows Q(n);                                         // continue to σ'
  std::vector<mpq_class> success1(n), failure1(n);   // end this round
  std::vector<std::vector<mpq_class>> terminal1(n_task, std::vector<mpq_class>(n));
  std::vector<Rows> Q_not(n_task, Rows(n));          // continue without reaching u this round
  std::vector<std::vector<mpq_class>> reach1(n_task, std::vector<mpq_class>(n));  // reach u this round
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [end, p] : explored.at(states[i])) {
      for (std::size_t u = 0; u < n_task; ++u) {
        if (end.reached[u]) reach1[u][i] += p;
        else if (end.kind == RoundEnd::Kind::Continue) Q_not[u][i][index.at(end.next)] += p;
      }
      switch (end.kind) {
        case RoundEnd::Kind::Continue: Q[i][index.at(end.next)] += p; break;
        case RoundEnd::Kind::Success:
          success1[i] += p;
          terminal1[static_cast<std::size_t>(end.next.task)][i] += p;
          break;
        case RoundEnd::Kind::Failure: failure1[i] += p; break;
      }
    }
  }

  const std::size_t lim = options.max_unknowns;
  const std::vector<mpq_class> success = least_fixed_point(Q, success1, lim);
  res.success = success[start];
  res.failure = least_fixed_point(Q, failure1, lim)[start];
  for (std::size_t t = 0; t < n_task; ++t)
    if (model.task.is_terminal(static_cast<StateId>(t))) res.terminal[t] = least_fixed_point(Q, terminal1[t], lim)[start];
  for (std::size_t u = 0; u < n_task; ++u) res.reach[u] = least_fixed_point(Q_not[u], reach1[u], lim)[start];
  if (options.edge_flows) res.edge_flow = edge_flows(model, rank, explored, states, index, start, lim);

  // Stuck, on its own: the states from which no round can ever end form Z; the trial is stuck exactly
  // when it enters Z (outside Z an end stays reachable, so staying outside forever has probability 0).
  std::vector<mpq_class> ends1(n);
  for (std::size_t i = 0; i < n; ++i) ends1[i] = success1[i] + failure1[i];
  const std::vector<mpq_class> can_end = least_fixed_point(Q, ends1, lim);  // > 0 iff an end is reachable
  Rows Q_outside_Z(n);
  std::vector<mpq_class> enter_Z(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (sgn(can_end[i]) == 0) {
      enter_Z[i] = 1;  // already in Z
      continue;
    }
    for (const auto& [j, p] : Q[i]) {
      if (sgn(can_end[j]) == 0) enter_Z[i] += p;
      else Q_outside_Z[i][j] += p;
    }
  }
  res.stuck = least_fixed_point(Q_outside_Z, enter_Z, lim)[start];

  // Expected rounds: x = 1 + Q x over the states where the trial has not ended; finite when stuck = 0.
  if (sgn(res.stuck) == 0) res.expected_rounds = least_fixed_point(Q, std::vector<mpq_class>(n, mpq_class(1)), lim)[start];
  // E[rounds · 1{success}] = w with w = succ1 + Q (a + w) = a + Q w, since a = succ1 + Q a.
  if (sgn(res.success) > 0) res.expected_rounds_given_success = least_fixed_point(Q, success, lim)[start] / res.success;

  // Horizon: the distribution over system states after each round, by direct iteration.
  res.success_within.assign(1, mpq_class(0));
  res.failure_within.assign(1, mpq_class(0));
  std::vector<mpq_class> mass(n);
  mass[start] = 1;
  for (std::size_t k = 1; k <= K; ++k) {
    std::vector<mpq_class> next(n);
    mpq_class succ = 0, fail = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (sgn(mass[i]) == 0) continue;
      succ += mass[i] * success1[i];
      fail += mass[i] * failure1[i];
      for (const auto& [j, p] : Q[i]) next[j] += mass[i] * p;
    }
    res.success_within.push_back(res.success_within.back() + succ);
    res.failure_within.push_back(res.failure_within.back() + fail);
    mass = std::move(next);
  }
  return res;
}

}  // namespace mrsc::test
