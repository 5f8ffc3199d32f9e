// Builds the CompiledModel of the Monte Carlo engine from a Model: alias tables for O(s, .),
// rules grouped by observation in file order, outcome codes of step 5 of docs/semantics.md.
#include "mrsc/montecarlo/CompiledModel.hpp"

#include "mrsc/montecarlo/RoundFold.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <string>

namespace mrsc::mc {
namespace {

std::string where(const SourceLoc& loc, const std::string& file) {
  return loc.known() ? loc.str() : (file.empty() ? std::string("<model>") : file);
}

void check_probability(const Probability& p, const SourceLoc& loc, const std::string& file, const char* what) {
  const double v = p.value();
  if (!(v >= 0.0 && v <= 1.0))
    throw InputError(where(loc, file) + ": " + what + " has probability " + p.text() + ", outside [0, 1]");
}

void check_id(int id, int count, const SourceLoc& loc, const std::string& file, const char* what) {
  if (id < 0 || id >= count)
    throw InputError(where(loc, file) + ": " + what + " id " + std::to_string(id) + " is out of range (0.." +
                     std::to_string(count - 1) + ")");
}

}  // namespace

namespace {

// A world outcome as a code of step 5: a task state entered, or stay, or fail.
std::int32_t outcome_code(const ActionOutcome<Probability>& o) {
  using K = ActionOutcome<Probability>::Kind;
  switch (o.kind) {
    case K::Stay: return kOutcomeStay;
    case K::Failure: return kOutcomeFail;
    case K::Move:
    case K::Success: return o.task;
  }
  return kOutcomeFail;
}

}  // namespace

CompiledModel compile(const Model& model) {
  if (!model.controller)
    throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller (add a `controller:` section, or use `mrsc synth`)");
  const Controller& ctl = *model.controller;
  const int states = model.state_count();
  const int observations = model.world.observations.size();
  const int actions = model.world.actions.size();
  const int istates = std::max(1, ctl.istates.size());
  const int messages = ctl.messages.size();
  const std::string& file = model.file;

  if (model.robots < 1) throw InputError(where(model.robots_loc, file) + ": the number of robots must be at least 1");
  if (states < 1) throw InputError(where({}, file) + ": the model has no task states");
  check_id(model.task.start, states, {}, file, "start state");
  if (static_cast<int>(model.task.terminal.size()) != states || static_cast<int>(model.task.children.size()) != states)
    throw InputError(where({}, file) + ": the task DAG is not finalised (call TaskDag::finalize)");
  if (static_cast<int>(model.world.O.by_state.size()) != states || static_cast<int>(model.world.P.by_state.size()) != states)
    throw InputError(where({}, file) + ": the observation and transition functions need one entry per task state");
  if (messages > kMaxMessages)
    throw InputError(where(ctl.loc, file) + ": the controller has " + std::to_string(messages) + " messages; at most " +
                     std::to_string(kMaxMessages) + " are supported");
  check_id(ctl.initial, istates, ctl.loc, file, "initial internal state");

  CompiledModel c;
  c.world = make_world(model);
  const WorldFunctions& world = *c.world;
  c.roles_matter = world.roles_matter();
  c.roles = world.role_count();
  c.initial_roles = world.initial_roles();
  c.robots = model.robots;
  c.state_count = states;
  c.observation_count = observations;
  c.start = model.task.start;
  c.initial_istate = ctl.initial;
  c.terminal.assign(model.task.terminal.begin(), model.task.terminal.end());

  // O(s, .) from the world functions, with ⊥ as one more outcome, zero weights left out. Where the
  // roles matter the observations change with the allocation: the trial runner asks the world then.
  c.alias_begin.push_back(0);
  std::vector<std::vector<std::pair<std::int32_t, double>>> observed(static_cast<std::size_t>(states));  // for the fold
  std::vector<ObservationChance<Probability>> chances;
  for (StateId s = 0; s < states; ++s) {
    if (!c.terminal[static_cast<std::size_t>(s)] && !c.roles_matter) {
      std::vector<double> weights;
      std::vector<std::int32_t> values;
      world.observe(s, nullptr, 0, chances);
      mpq_class nothing(1);
      for (const auto& w : chances) {
        check_id(w.obs, observations, {}, file, "observation");
        check_probability(w.p, {}, file, "an observation");
        nothing -= w.p.exact();
        weights.push_back(w.p.value());
        values.push_back(w.obs);
      }
      if (sgn(nothing) > 0) {  // sums within the reader's tolerance above 1 leave nothing
        weights.push_back(nothing.get_d());
        values.push_back(kNoObservation);
      }
      build_alias(weights, values, c.alias);
      for (std::size_t i = 0; i < weights.size(); ++i)
        if (weights[i] > 0.0) observed[static_cast<std::size_t>(s)].emplace_back(values[i], weights[i]);
    }
    c.alias_begin.push_back(static_cast<std::uint32_t>(c.alias.size()));
  }

  // Rules by observation, each list in file order (the fall-through order).
  auto group = [&](auto& out, auto& begin, const auto& rules, auto make) {
    begin.assign(static_cast<std::size_t>(observations) + 1, 0);
    for (ObsId x = 0; x < observations; ++x) {
      begin[static_cast<std::size_t>(x)] = static_cast<std::uint32_t>(out.size());
      for (const auto& r : rules)
        if (r.on == x && !r.p.is_zero()) out.push_back(make(r));
    }
    begin[static_cast<std::size_t>(observations)] = static_cast<std::uint32_t>(out.size());
  };
  for (const auto& r : ctl.istate) {
    check_id(r.on, observations, r.loc, file, "IState rule observation");
    if (r.in != kAnyIState) check_id(r.in, istates, r.loc, file, "IState rule internal state");
    check_id(r.to, istates, r.loc, file, "IState rule target internal state");
    check_probability(r.p, r.loc, file, "an IState rule");
  }
  for (const auto& r : ctl.comm) {
    check_id(r.on, observations, r.loc, file, "Comm rule observation");
    check_id(r.send, std::max(messages, 0), r.loc, file, "Comm rule message");
    check_probability(r.p, r.loc, file, "a Comm rule");
  }
  for (const auto& r : ctl.act) {
    check_id(r.on, observations, r.loc, file, "Act rule observation");
    if (r.in != kAnyIState) check_id(r.in, istates, r.loc, file, "Act rule internal state");
    check_id(r.action, actions, r.loc, file, "Act rule action");
    for (MessageId m : r.needs) check_id(m, messages, r.loc, file, "Act rule message");
    check_probability(r.p, r.loc, file, "an Act rule");
  }
  group(c.istate, c.istate_begin, ctl.istate,
        [](const IStateRule& r) { return CompiledModel::IStateStep{r.in, r.to, r.p.value()}; });
  group(c.comm, c.comm_begin, ctl.comm,
        [](const CommRule& r) { return CompiledModel::CommStep{std::uint64_t{1} << r.send, r.p.value()}; });
  group(c.act, c.act_begin, ctl.act, [](const ActRule& r) {
    std::uint64_t needs = 0;
    for (MessageId m : r.needs) needs |= std::uint64_t{1} << m;
    return CompiledModel::ActStep{r.in, r.action, needs, r.p.value()};
  });
  c.messages_matter = std::any_of(c.act.begin(), c.act.end(), [](const auto& a) { return a.needs != 0; });
  c.istate_count = istates;

  // P(s, a, .) of the listed actions as alias tables over outcome codes, each distribution divided
  // by its total (semantics.md: sums within 1e-9 of 1), outcomes of probability 0 left out. Every
  // other action has the world's unlisted effect, one more table of one cell per state.
  c.effects_begin.push_back(0);
  c.action_count = actions;
  std::vector<ActionOutcome<Probability>> outcomes;
  std::vector<double> weights;
  std::vector<std::int32_t> codes;
  std::vector<CompiledModel::Effect> unlisted_effects;
  for (StateId s = 0; s < states; ++s) {
    std::vector<CompiledModel::Effect> listed;
    if (!c.terminal[static_cast<std::size_t>(s)] && !c.roles_matter) {
      for (ActionId a : world.listed_actions(s)) {
        check_id(a, actions, {}, file, "listed action");
        world.apply(s, nullptr, 0, a, outcomes);
        double total = 0.0;
        for (const auto& o : outcomes) {
          check_probability(o.p, {}, file, "an outcome");
          total += o.p.value();
        }
        if (!(total > 0.0))
          throw InputError(where({}, file) + ": the outcomes of action " + model.action_name(a) + " in state " +
                           model.state_name(s) + " have total probability 0");
        weights.clear();
        codes.clear();
        for (const auto& o : outcomes)
          if (o.p.value() > 0.0) {
            weights.push_back(o.p.value() / total);
            codes.push_back(outcome_code(o));
          }
        const auto first = static_cast<std::uint32_t>(c.outcome_alias.size());
        build_alias(weights, codes, c.outcome_alias);
        listed.push_back({a, first, static_cast<std::uint32_t>(codes.size())});
      }
    }
    std::sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) { return a.action < b.action; });
    for (std::size_t i = 1; i < listed.size(); ++i)
      if (listed[i].action == listed[i - 1].action)
        throw InputError(where({}, file) + ": state " + model.state_name(s) + " lists action " +
                         model.action_name(listed[i].action) + " twice");
    c.effects.insert(c.effects.end(), listed.begin(), listed.end());
    c.effects_begin.push_back(static_cast<std::uint32_t>(c.effects.size()));
    // What every other action does here: ask the world about the first action it does not list.
    std::int32_t unlisted = kOutcomeStay;
    if (!c.terminal[static_cast<std::size_t>(s)] && !c.roles_matter) {
      ActionId other = 0;
      while (other < actions && std::any_of(listed.begin(), listed.end(), [&](const auto& e) { return e.action == other; })) ++other;
      if (other < actions) {
        world.apply(s, nullptr, 0, other, outcomes);
        if (outcomes.size() == 1) unlisted = outcome_code(outcomes[0]);
        else throw InputError(where({}, file) + ": an unlisted action has no single outcome in state " + model.state_name(s));
      }
    }
    unlisted_effects.push_back({-1, static_cast<std::uint32_t>(c.outcome_alias.size()), 1});
    c.outcome_alias.push_back({~std::uint64_t{0}, unlisted, unlisted});
  }
  for (const auto& e : unlisted_effects) {
    c.unlisted_effect.push_back(static_cast<std::uint32_t>(c.effects.size()));
    c.effects.push_back(e);
  }
  // The direct index of step 5, where it is small enough (4 bytes per state and action).
  if (!c.roles_matter && static_cast<double>(states) * static_cast<double>(actions) <= 1 << 24) {
    std::vector<std::uint32_t> index(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions));
    for (StateId s = 0; s < states; ++s)
      for (ActionId a = 0; a < actions; ++a)  // found by the search while c.effect_index is empty
        index[static_cast<std::size_t>(s) * static_cast<std::size_t>(actions) + static_cast<std::size_t>(a)] =
            static_cast<std::uint32_t>(&c.effect(s, a) - c.effects.data());
    c.effect_index = std::move(index);
  }

  // Dead states: over-approximate what can fire (any internal state; any message some robot could
  // send in this state, at most one per robot), and check that none of it changes the state.
  c.dead.assign(static_cast<std::size_t>(states), 0);
  for (StateId s = 0; s < states; ++s) {
    if (c.terminal[static_cast<std::size_t>(s)]) continue;
    if (c.roles_matter) continue;  // a population world's allocation always moves: never dead
    const std::vector<ObsId>& seen = world.possible_observations(s);
    auto sendable_on = [&](ObsId x) {
      std::uint64_t bits = 0;
      for (std::uint32_t i = c.comm_begin[static_cast<std::size_t>(x)]; i < c.comm_begin[static_cast<std::size_t>(x) + 1]; ++i)
        bits |= c.comm[i].bit;
      return bits;
    };
    std::uint64_t sendable = 0;
    for (ObsId x : seen) sendable |= sendable_on(x);
    bool can_change = false;
    for (ObsId x : seen) {
      for (std::uint32_t i = c.act_begin[static_cast<std::size_t>(x)]; i < c.act_begin[static_cast<std::size_t>(x) + 1]; ++i) {
        const auto& rule = c.act[i];
        const int needed = std::popcount(rule.needs);
        const bool feasible = model.robots == 1 ? ((rule.needs & ~sendable_on(x)) == 0 && needed <= 1)
                                                : ((rule.needs & ~sendable) == 0 && needed <= model.robots);
        if (!feasible) continue;
        // Every value of an effect's cells has positive probability (zero weights were left out).
        const CompiledModel::Effect& e = c.effect(s, rule.action);
        for (std::uint32_t k = e.first; k < e.first + e.count; ++k)
          if (c.outcome_alias[k].own != kOutcomeStay || c.outcome_alias[k].alias != kOutcomeStay) can_change = true;
      }
    }
    c.dead[static_cast<std::size_t>(s)] = can_change ? 0 : 1;
  }
  fold_rounds(c, observed);
  return c;
}

}  // namespace mrsc::mc
