// The test model builder: collects named facts, then resolves names to ids the way the reader does
// (non-terminal states first, then terminals) and fills the plain Model of lib/model/Model.hpp.
#include "support/ModelBuilder.hpp"

#include "mrsc/model/Errors.hpp"

#include <algorithm>

namespace mrsc::test {
namespace {

void add_unique(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

bool reserved(const std::string& name) { return name == "fail" || name == "stay"; }

}  // namespace

Probability q(std::string_view text) {
  std::string why;
  auto p = Probability::parse(text, &why);
  if (!p) throw InputError("bad probability '" + std::string(text) + "': " + why);
  return *p;
}

void ModelBuilder::mention(const std::string& state) {
  if (reserved(state)) throw InputError("'" + state + "' cannot be a task state");
  add_unique(states_, state);
}

ModelBuilder& ModelBuilder::name(std::string text) { name_ = std::move(text); return *this; }
ModelBuilder& ModelBuilder::robots(int n) { robots_ = n; return *this; }
ModelBuilder& ModelBuilder::unlisted(UnlistedPolicy policy) { unlisted_ = policy; return *this; }

ModelBuilder& ModelBuilder::state(const std::string& state) {
  mention(state);
  return *this;
}

ModelBuilder& ModelBuilder::start(const std::string& state) {
  mention(state);
  start_ = state;
  return *this;
}

ModelBuilder& ModelBuilder::terminal(const std::string& state) {
  mention(state);
  add_unique(terminals_, state);
  return *this;
}

ModelBuilder& ModelBuilder::edge(const std::string& from, const std::string& to) {
  mention(from), mention(to);
  edges_.emplace_back(from, to);
  return *this;
}

ModelBuilder& ModelBuilder::observe(const std::string& state, const std::string& obs, const Probability& p) {
  mention(state);
  obs_.push_back({state, obs, p});
  return *this;
}

ModelBuilder& ModelBuilder::outcome(const std::string& state, const std::string& action, const std::string& target,
                                    const Probability& p) {
  mention(state);
  if (!reserved(target)) mention(target);
  outcomes_.push_back({state, action, target, p});
  return *this;
}

ModelBuilder& ModelBuilder::initial(const std::string& istate) { initial_ = istate; return *this; }

ModelBuilder& ModelBuilder::istate(const std::string& istate) {
  add_unique(istates_, istate);
  return *this;
}

ModelBuilder& ModelBuilder::istate_rule(const std::string& in, const std::string& obs, const std::string& to,
                                        const Probability& p) {
  istate_.push_back({in, obs, to, p});
  return *this;
}

ModelBuilder& ModelBuilder::comm_rule(const std::string& obs, const std::string& message, const Probability& p) {
  add_unique(messages_, message);
  comm_.push_back({obs, message, p});
  return *this;
}

ModelBuilder& ModelBuilder::act_rule(const std::string& obs, const std::string& in,
                                     const std::vector<std::string>& needs, const std::string& action,
                                     const Probability& p) {
  for (const auto& c : needs) add_unique(messages_, c);
  act_.push_back({obs, in, needs, action, p});
  return *this;
}

ModelBuilder& ModelBuilder::message(const std::string& message) {
  add_unique(messages_, message);
  return *this;
}

Model ModelBuilder::build() const {
  Model m;
  m.name = name_;
  m.robots = robots_;
  World& w = m.world;

  // States: the non-terminal ones in order of mention, then the terminals in order.
  for (const auto& s : states_)
    if (std::find(terminals_.begin(), terminals_.end(), s) == terminals_.end()) w.states.intern(s);
  for (const auto& s : terminals_) w.states.intern(s);
  const int n = w.states.size();
  auto state = [&](const std::string& s) { return *w.states.find(s); };
  w.state_loc.assign(static_cast<std::size_t>(n), SourceLoc{});

  w.O.by_state.assign(static_cast<std::size_t>(n), {});
  for (const auto& o : obs_)
    w.O.by_state[static_cast<std::size_t>(state(o.state))].push_back({w.observations.intern(o.obs), o.p, {}});

  w.P.unlisted = unlisted_;
  w.P.by_state.assign(static_cast<std::size_t>(n), {});
  for (const auto& o : outcomes_) {
    auto& effects = w.P.by_state[static_cast<std::size_t>(state(o.state))];
    const ActionId a = w.actions.intern(o.action);
    auto it = std::find_if(effects.begin(), effects.end(), [&](const ActionEffect& e) { return e.action == a; });
    if (it == effects.end()) {
      effects.push_back(ActionEffect{a, {}, {}});
      it = effects.end() - 1;
    }
    Outcome out;
    out.p = o.p;
    if (o.target == "fail") out.kind = Outcome::Kind::Fail;
    else if (o.target == "stay") out.kind = Outcome::Kind::Stay;
    else out.kind = Outcome::Kind::Task, out.target = state(o.target);
    it->outcomes.push_back(out);
  }

  // Task.
  if (states_.empty()) throw InputError("model builder: no task state");
  m.task.start = state(start_.empty() ? states_.front() : start_);
  for (const auto& t : terminals_) m.task.terminals.push_back(state(t));
  for (const auto& [from, to] : edges_) m.task.edges.push_back(TaskEdge{state(from), state(to), {}});
  m.task.finalize(n);

  // Controller.
  Controller c;
  c.initial = c.istates.intern(initial_);
  auto istate = [&](const std::string& s) {
    if (s == "*") return kAnyIState;
    return static_cast<IStateId>(c.istates.intern(s));
  };
  for (const auto& s : istates_) c.istates.intern(s);
  for (const auto& msg : messages_) c.messages.intern(msg);
  for (const auto& r : istate_) {
    IStateRule rule;
    rule.in = istate(r.in);
    rule.on = w.observations.intern(r.obs);
    if (r.to == "*") throw InputError("model builder: an IState rule cannot move to '*'");
    rule.to = istate(r.to);
    rule.p = r.p;
    c.istate.push_back(rule);
  }
  for (const auto& r : comm_) {
    CommRule rule;
    rule.on = w.observations.intern(r.obs);
    rule.send = *c.messages.find(r.message);
    rule.p = r.p;
    c.comm.push_back(rule);
  }
  for (const auto& r : act_) {
    ActRule rule;
    rule.on = w.observations.intern(r.obs);
    rule.in = istate(r.in);
    for (const auto& msg : r.needs) rule.needs.push_back(*c.messages.find(msg));
    std::sort(rule.needs.begin(), rule.needs.end());
    rule.needs.erase(std::unique(rule.needs.begin(), rule.needs.end()), rule.needs.end());
    rule.action = w.actions.intern(r.action);
    rule.p = r.p;
    c.act.push_back(rule);
  }
  w.action_specs.assign(static_cast<std::size_t>(w.actions.size()), ActionSpec{});
  m.controller = std::move(c);
  return m;
}

}  // namespace mrsc::test
