// The graph-level and distribution checks of docs/model-format.md ("Validation", "Warnings").
// Section 3.3 requires the task to be a DAG in which every vertex has a path to a terminal vertex.
#include "mrsc/parse/ModelValidate.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <algorithm>

namespace mrsc {
namespace {

const mpq_class& tolerance() {
  static const mpq_class tol(1, 1000000000);  // 1e-9, as the model format promises
  return tol;
}

std::string sum_text(const mpq_class& s) {
  std::string exact = exact_text(s);
  std::string approx = std::to_string(s.get_d());
  return exact.size() <= 24 ? exact : approx;
}

// "S0 -> S1 -> S0", with the middle of a long cycle elided so the message stays a line.
std::string cycle_text(const Model& m, const std::vector<StateId>& cycle) {
  std::string out;
  const std::size_t n = cycle.size(), keep = 10;
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 2 * keep && i == keep) {
      out += "... (" + std::to_string(n - 2 * keep) + " more) -> ";
      i = n - keep - 1;
      continue;
    }
    out += m.state_name(cycle[i]) + " -> ";
  }
  return out + m.state_name(cycle.front());
}

// Depth-first search with an explicit stack (a task of 100 000 states in a line must not exhaust the
// call stack): each frame is a state and the index of its next child.
void check_cycle(const Model& m) {
  const TaskDag& t = m.task;
  const int n = m.state_count();
  std::vector<char> color(static_cast<std::size_t>(n), 0);  // 0 new, 1 on the stack, 2 done
  std::vector<std::pair<StateId, std::size_t>> stack;
  for (StateId root = 0; root < n; ++root) {
    if (color[static_cast<std::size_t>(root)] != 0) continue;
    color[static_cast<std::size_t>(root)] = 1;
    stack.emplace_back(root, 0);
    while (!stack.empty()) {
      const StateId u = stack.back().first;
      const auto& children = t.children[static_cast<std::size_t>(u)];
      if (stack.back().second == children.size()) {
        color[static_cast<std::size_t>(u)] = 2;
        stack.pop_back();
        continue;
      }
      const StateId v = children[stack.back().second++];
      if (color[static_cast<std::size_t>(v)] == 1) {
        std::vector<StateId> cycle;
        bool in = false;
        for (const auto& frame : stack) {
          in = in || frame.first == v;
          if (in) cycle.push_back(frame.first);
        }
        SourceLoc loc;
        for (const auto& e : t.edges)
          if (e.from == u && e.to == v) loc = e.loc;
        throw InputError(loc, "the task graph has a cycle: " + cycle_text(m, cycle) + " (the task must be a DAG, Section 3.3)");
      }
      if (color[static_cast<std::size_t>(v)] == 0) {
        color[static_cast<std::size_t>(v)] = 1;
        stack.emplace_back(v, 0);
      }
    }
  }
}

void check_terminal_edges(const Model& m) {
  for (const auto& e : m.task.edges)
    if (m.task.is_terminal(e.from))
      throw InputError(e.loc, "task edge [" + m.state_name(e.from) + ", " + m.state_name(e.to) + "] leaves terminal state '" +
                                  m.state_name(e.from) + "': the trial ends there");
}

void check_paths_to_terminal(const Model& m) {
  const int n = m.state_count();
  std::vector<std::vector<StateId>> parents(static_cast<std::size_t>(n));
  for (const auto& e : m.task.edges) parents[static_cast<std::size_t>(e.to)].push_back(e.from);
  // Backward search from the terminals over the edges.
  std::vector<char> ok(static_cast<std::size_t>(n), 0);
  std::vector<StateId> work(m.task.terminals.begin(), m.task.terminals.end());
  for (StateId t : work) ok[static_cast<std::size_t>(t)] = 1;
  while (!work.empty()) {
    StateId v = work.back();
    work.pop_back();
    for (StateId u : parents[static_cast<std::size_t>(v)])
      if (!ok[static_cast<std::size_t>(u)]) {
        ok[static_cast<std::size_t>(u)] = 1;
        work.push_back(u);
      }
  }
  for (StateId s = 0; s < n; ++s)
    if (!ok[static_cast<std::size_t>(s)])
      throw InputError(m.world.state_loc[static_cast<std::size_t>(s)],
                       "task state '" + m.state_name(s) + "' has no path to a terminal state along task.edges (Section 3.3 requires one from every task state)");
}

void check_distributions(const Model& m) {
  for (StateId s = 0; s < m.state_count(); ++s) {
    if (m.task.is_terminal(s)) continue;
    mpq_class sum(0);
    for (const auto& w : m.world.O.of(s)) sum += w.p.exact();
    if (sum - 1 > tolerance())
      throw InputError(m.world.state_loc[static_cast<std::size_t>(s)],
                       "the observation probabilities of state '" + m.state_name(s) + "' sum to " + sum_text(sum) +
                           ", more than 1 (the rest, 1 - sum, is the probability of observing nothing)");
    for (const auto& w : m.world.O.of(s))
      for (const auto& w2 : m.world.O.of(s))
        if (&w2 < &w && w2.obs == w.obs)
          throw InputError(w.loc, "observation " + m.obs_name(w.obs) + " is listed twice for state '" + m.state_name(s) + "'");
    for (const auto& e : m.world.P.by_state[static_cast<std::size_t>(s)]) {
      mpq_class total(0);
      for (const auto& o : e.outcomes) total += o.p.exact();
      mpq_class diff = total - 1;
      if (abs(diff) > tolerance())
        throw InputError(e.loc, "the outcome probabilities of action " + m.action_name(e.action) + " in state '" +
                                    m.state_name(s) + "' sum to " + sum_text(total) + ", expected 1");
      for (const auto& e2 : m.world.P.by_state[static_cast<std::size_t>(s)])
        if (&e2 < &e && e2.action == e.action)
          throw InputError(e.loc, "action " + m.action_name(e.action) + " is listed twice for state '" + m.state_name(s) + "'");
    }
  }
}

void check_triggers(const Model& m) {
  if (!m.controller) return;
  int index = 0;
  for (const auto& r : m.controller->act) {
    ++index;
    const auto& spec = m.world.action_specs[static_cast<std::size_t>(r.action)];
    if (spec.trigger && *spec.trigger != r.on)
      throw InputError(r.loc, "Act rule " + std::to_string(index) + " (" + rule_text(m, r) + ") pairs action " +
                                  m.action_name(r.action) + " with observation " + m.obs_name(r.on) + ", but " +
                                  m.action_name(r.action) + " can only be done on its trigger " + m.obs_name(*spec.trigger) +
                                  " (world.actions)");
  }
}

// A population world's actions are the role switches of world.actions (Eq. 5.3); any other action
// would have no meaning there.
void check_population_actions(const Model& m) {
  if (!m.population || !m.controller) return;
  int index = 0;
  for (const auto& r : m.controller->act) {
    ++index;
    const auto& sw = m.population->switches;
    if (static_cast<std::size_t>(r.action) >= sw.size() || !sw[static_cast<std::size_t>(r.action)])
      throw InputError(r.loc, "Act rule " + std::to_string(index) + " (" + rule_text(m, r) + ") does action " + m.action_name(r.action) +
                                  ", which world.actions does not declare; in a population world every action is a role switch {switch: ROLE}");
  }
}

void warn(std::vector<Diagnostic>& out, const SourceLoc& loc, std::string msg) {
  out.push_back(Diagnostic{Diagnostic::Severity::Warning, loc, std::move(msg)});
}

void collect_warnings(const Model& m, std::vector<Diagnostic>& out) {
  // Task states not reachable from the start along task edges can never be visited.
  std::vector<char> seen(static_cast<std::size_t>(m.state_count()), 0);
  std::vector<StateId> work{m.task.start};
  seen[static_cast<std::size_t>(m.task.start)] = 1;
  while (!work.empty()) {
    StateId u = work.back();
    work.pop_back();
    for (StateId v : m.task.children[static_cast<std::size_t>(u)])
      if (!seen[static_cast<std::size_t>(v)]) {
        seen[static_cast<std::size_t>(v)] = 1;
        work.push_back(v);
      }
  }
  for (StateId s = 0; s < m.state_count(); ++s)
    if (!seen[static_cast<std::size_t>(s)])
      warn(out, m.world.state_loc[static_cast<std::size_t>(s)], "task state '" + m.state_name(s) + "' is not reachable from the start state '" + m.state_name(m.task.start) + "' along task.edges");

  if (!m.controller) return;
  const Controller& c = *m.controller;
  auto occurs = [&](ObsId x) {
    if (m.population)  // a population world's observations are its predicates (any may hold)
      return std::any_of(m.population->observations.begin(), m.population->observations.end(),
                         [&](const ObservationPredicate& p) { return p.obs == x; });
    for (StateId s = 0; s < m.state_count(); ++s)
      if (!m.task.is_terminal(s))
        for (const auto& w : m.world.O.of(s))
          if (w.obs == x && !w.p.is_zero()) return true;
    return false;
  };
  int i = 0;
  for (const auto& r : c.istate) {
    ++i;
    if (!occurs(r.on)) warn(out, r.loc, "IState rule " + std::to_string(i) + " (" + rule_text(m, r) + ") can never fire: observation " + m.obs_name(r.on) + " never occurs in any task state");
  }
  i = 0;
  for (const auto& r : c.comm) {
    ++i;
    if (!occurs(r.on)) warn(out, r.loc, "Comm rule " + std::to_string(i) + " (" + rule_text(m, r) + ") can never fire: observation " + m.obs_name(r.on) + " never occurs in any task state");
  }
  i = 0;
  for (const auto& r : c.act) {
    ++i;
    if (!occurs(r.on)) warn(out, r.loc, "Act rule " + std::to_string(i) + " (" + rule_text(m, r) + ") can never fire: observation " + m.obs_name(r.on) + " never occurs in any task state");
    for (MessageId need : r.needs) {
      bool sent = std::any_of(c.comm.begin(), c.comm.end(), [&](const CommRule& cr) { return cr.send == need && !cr.p.is_zero(); });
      if (!sent) warn(out, r.loc, "Act rule " + std::to_string(i) + " (" + rule_text(m, r) + ") needs message " + c.messages.name(need) + ", which no Comm rule sends: it can never fire");
    }
    if (m.population) continue;  // its actions are all declared (check_population_actions)
    bool listed = m.world.action_specs[static_cast<std::size_t>(r.action)].trigger.has_value();
    for (StateId s = 0; s < m.state_count() && !listed; ++s)
      if (!m.task.is_terminal(s) && m.world.P.find(s, r.action)) listed = true;
    if (!listed)
      warn(out, r.loc, "Act rule " + std::to_string(i) + ": action " + m.action_name(r.action) + " is not listed in any state, so it follows world.unlisted (" +
                           (m.world.P.unlisted == UnlistedPolicy::Fail ? "fail" : "stay") + ") everywhere");
  }
  if (c.declared) {
    ControllerClass actual = classify(c);
    if (!(actual == *c.declared))
      warn(out, c.declared_loc, "controller.class says " + c.declared->str() + " but the rules make it " + actual.str() + " (docs/model-format.md, \"Controller class\")");
  }
}

}  // namespace

void validate_model(const Model& m, std::vector<Diagnostic>& warnings) {
  check_terminal_edges(m);
  check_cycle(m);
  check_paths_to_terminal(m);
  if (!m.population) check_distributions(m);  // a population world's distributions are exact by construction
  check_triggers(m);
  check_population_actions(m);
  collect_warnings(m, warnings);
}

}  // namespace mrsc
