// One robot's round, steps 1-4 of docs/semantics.md, as exact probabilities: observe (the world's
// O), IState with fall-through (Fig. 3.3 lines 6-8), Comm (lines 9-11), Act given Cr (lines 12-14).
#include "mrsc/verifier/chain/RobotOutcomes.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/chain/Interval.hpp"
#include "mrsc/verifier/chain/RatFun.hpp"

#include <algorithm>

namespace mrsc {

namespace {
constexpr int kMaxRelevantMessages = 16;  // 2^16 message sets per task state; beyond is a LimitError
}

template <class Scalar>
RobotOutcomes<Scalar>::RobotOutcomes(const Model& model, const WorldFunctions& world, ActTypes& types, const RuleParameters* parameters)
    : model_(model),
      world_(world),
      types_(types),
      parameters_(parameters),
      rules_on_(static_cast<std::size_t>(model.world.observations.size())),
      rules_(static_cast<std::size_t>(model.state_count())) {
  const Controller& c = *model.controller;
  for (std::size_t i = 0; i < c.istate.size(); ++i) rules_on_[static_cast<std::size_t>(c.istate[i].on)].istate.push_back(static_cast<int>(i));
  for (std::size_t i = 0; i < c.comm.size(); ++i) rules_on_[static_cast<std::size_t>(c.comm[i].on)].comm.push_back(static_cast<int>(i));
  for (std::size_t i = 0; i < c.act.size(); ++i) rules_on_[static_cast<std::size_t>(c.act[i].on)].act.push_back(static_cast<int>(i));
  if (!world.roles_matter()) {
    // The context of a task-graph world is its task state: build them all up front, ids = StateId.
    for (StateId s = 0; s < model.state_count(); ++s) make_context(s, nullptr, 0);
  }
}

template <class Scalar>
const TaskStateRules& RobotOutcomes<Scalar>::rules(StateId s) {
  auto& slot = rules_[static_cast<std::size_t>(s)];
  if (slot) return *slot;
  auto t = std::make_unique<TaskStateRules>();
  const Controller& c = *model_.controller;
  std::vector<char> needed(static_cast<std::size_t>(c.messages.size()), 0), sendable(needed);
  if (!model_.task.is_terminal(s)) {
    for (ObsId x : world_.possible_observations(s)) {
      const RulesOn& on = rules_on_[static_cast<std::size_t>(x)];
      for (int i : on.act)
        for (MessageId m : c.act[static_cast<std::size_t>(i)].needs) needed[static_cast<std::size_t>(m)] = 1;
      for (int i : on.comm)
        if (!is_zero(prob<Scalar>(c.comm[static_cast<std::size_t>(i)].p)) || parameters_) sendable[static_cast<std::size_t>(c.comm[static_cast<std::size_t>(i)].send)] = 1;
    }
  }
  for (MessageId m : tracked_) needed[static_cast<std::size_t>(m)] = 1;
  t->local_of_message.assign(needed.size(), -1);
  for (MessageId m = 0; m < c.messages.size(); ++m)
    if (needed[static_cast<std::size_t>(m)] && sendable[static_cast<std::size_t>(m)]) {
      t->local_of_message[static_cast<std::size_t>(m)] = static_cast<int>(t->relevant.size());
      t->relevant.push_back(m);
      auto it = std::find(tracked_.begin(), tracked_.end(), m);
      t->tracked_bit.push_back(it == tracked_.end() ? -1 : static_cast<int>(it - tracked_.begin()));
    }
  if (static_cast<int>(t->relevant.size()) > kMaxRelevantMessages)
    throw LimitError("task state '" + model_.state_name(s) + "' has " + std::to_string(t->relevant.size()) +
                     " messages that are both sent and needed there; the exact engine handles at most " +
                     std::to_string(kMaxRelevantMessages) + " (use mrsc simulate)");
  slot = std::move(t);
  return *slot;
}

template <class Scalar>
const typename RobotOutcomes<Scalar>::Context& RobotOutcomes<Scalar>::make_context(StateId s, const std::uint32_t* roles, RoleId own) {
  Context ctx;
  ctx.s = s;
  ctx.own = own;
  Scalar observed(0);
  if (!model_.task.is_terminal(s)) {
    std::vector<ObservationChance<Probability>> chances;
    world_.observe(s, roles, own, chances);
    for (const auto& c : chances) {
      Observation o{c.obs, prob<Scalar>(c.p)};
      observed += o.p;
      ctx.observations.push_back(std::move(o));
    }
  }
  // "Nothing observed" takes the rest; sums within the reader's 1e-9 tolerance above 1 leave none.
  ctx.nothing = Scalar(1) - observed;
  if (!is_positive(ctx.nothing)) ctx.nothing = Scalar(0);
  contexts_.push_back(std::move(ctx));
  return contexts_.back();
}

template <class Scalar>
int RobotOutcomes<Scalar>::context(StateId s, const std::uint32_t* roles, RoleId own) {
  if (!world_.roles_matter()) return s;
  const int R = world_.role_count();
  key_.clear();
  key_.push_back(static_cast<std::uint32_t>(s));
  key_.push_back(static_cast<std::uint32_t>(own));
  key_.insert(key_.end(), roles, roles + R);
  int& slot = context_index_[key_];
  if (slot == 0) {
    make_context(s, roles, own);
    slot = static_cast<int>(contexts_.size());
  }
  return slot - 1;
}

template <class Scalar>
bool RobotOutcomes<Scalar>::no_effect(StateId s, RoleId own, ActionId a) {
  const std::uint64_t key = (static_cast<std::uint64_t>(s) << 40) ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(own)) << 28) ^
                            static_cast<std::uint32_t>(a);
  auto it = no_effect_.find(key);
  if (it != no_effect_.end()) return it->second;
  const bool inert = world_.inert(s, own, a);
  no_effect_.emplace(key, inert);
  return inert;
}

template <class Scalar>
const std::vector<RobotOutcome<Scalar>>& RobotOutcomes<Scalar>::outcomes(int ctx_id, IStateId m, std::uint32_t S) {
  const std::uint64_t key = (static_cast<std::uint64_t>(ctx_id) << 40) ^ (static_cast<std::uint64_t>(m) << 20) ^ S;
  auto found = cache_.find(key);
  if (found != cache_.end()) return found->second;

  const Context& ctx = contexts_[static_cast<std::size_t>(ctx_id)];
  const StateId s = ctx.s;
  const TaskStateRules& t = rules(s);
  const Controller& c = *model_.controller;
  std::vector<RobotOutcome<Scalar>> out;
  auto add = [&](IStateId next, int act, int message, const Scalar& p) {
    if (is_zero(p)) return;
    for (auto& o : out)
      if (o.next == next && o.act == act && o.message == message) {
        o.p += p;
        return;
      }
    out.push_back(RobotOutcome<Scalar>{next, act, message, p});
  };

  // Step 1: observe nothing (matches no rule: keeps m, sends nothing, competency action).
  add(m, kNoAct, kNoMessage, ctx.nothing);

  for (const auto& o : ctx.observations) {
    const RulesOn& on = rules_on_[static_cast<std::size_t>(o.x)];
    // Step 2: IState, ordered with fall-through; `*` matches any m; the rest keeps m.
    std::vector<std::pair<IStateId, Scalar>> next;
    Scalar go_on(1);
    for (int i : on.istate) {
      const IStateRule& r = c.istate[static_cast<std::size_t>(i)];
      if (r.in != kAnyIState && r.in != m) continue;
      Scalar fire = go_on * rule_p(r.p, &RuleParameters::istate, i);
      if (!is_zero(fire)) next.emplace_back(r.to, fire);
      go_on -= fire;
    }
    if (!is_zero(go_on)) next.emplace_back(m, go_on);

    // Step 3: Comm, ordered with fall-through; at most one message. Relevant messages outside S
    // contradict Cr = S and are dropped; irrelevant ones are as good as none.
    std::vector<std::pair<int, Scalar>> sent;  // local message index or kNoMessage
    Scalar silent(1);
    for (int i : on.comm) {
      const CommRule& r = c.comm[static_cast<std::size_t>(i)];
      Scalar fire = silent * rule_p(r.p, &RuleParameters::comm, i);
      silent -= fire;
      if (is_zero(fire)) continue;
      int local = t.local_of_message[static_cast<std::size_t>(r.send)];
      if (local < 0) {
        sent.emplace_back(kNoMessage, fire);
      } else if (S & (1u << local)) {
        sent.emplace_back(local, fire);
      }
    }
    if (!is_zero(silent)) sent.emplace_back(kNoMessage, silent);

    for (const auto& [m2, p_m2] : next) {
      // Step 4: Act, ordered with fall-through, on the UPDATED internal state, every needed message
      // in Cr = S; if none fires, the competency action.
      std::vector<std::pair<int, Scalar>> acts;
      Scalar idle(1);
      for (int i : on.act) {
        const ActRule& r = c.act[static_cast<std::size_t>(i)];
        if (r.in != kAnyIState && r.in != m2) continue;
        bool have = true;
        for (MessageId need : r.needs) {
          int local = t.local_of_message[static_cast<std::size_t>(need)];
          if (local < 0 || !(S & (1u << local))) have = false;
        }
        if (!have) continue;
        Scalar fire = idle * rule_p(r.p, &RuleParameters::act, i);
        idle -= fire;
        if (is_zero(fire)) continue;
        // An action that cannot change anything from here on is as good as a competency action
        // (it can neither move, succeed nor fail): folding it in shrinks the act multisets.
        if (no_effect(s, ctx.own, r.action)) {
          acts.emplace_back(kNoAct, fire);
        } else if (const auto idle = world_.idle_probability(ctx.own, r.action)) {
          // A switch that does not take effect changes nothing whatever the order: it is a
          // competency action too, and the act's effect is taken given that it does (EffectTable).
          const Scalar q = prob<Scalar>(*idle);
          acts.emplace_back(types_.of(ctx.own, m2, types_.track_rules() ? i : r.action), Scalar(fire * (Scalar(1) - q)));
          acts.emplace_back(kNoAct, Scalar(fire * q));
        } else {
          acts.emplace_back(types_.of(ctx.own, m2, types_.track_rules() ? i : r.action), fire);
        }
      }
      if (!is_zero(idle)) acts.emplace_back(kNoAct, idle);
      // Merge the competency entries (several folded rules plus the default).
      for (std::size_t k = 1; k < acts.size(); ++k)
        for (std::size_t j = 0; j < k; ++j)
          if (acts[j].first == acts[k].first && !is_zero(acts[k].second)) {
            acts[j].second += acts[k].second;
            acts[k].second = Scalar(0);
          }
      for (const auto& [msg, p_msg] : sent)
        for (const auto& [act, p_act] : acts) {
          Scalar p = o.p * p_m2 * p_msg * p_act;
          add(m2, act, msg, p);
        }
    }
  }
  return cache_.emplace(key, std::move(out)).first->second;
}

template class RobotOutcomes<double>;
template class RobotOutcomes<mpq_class>;
template class RobotOutcomes<Dual>;
template class RobotOutcomes<Interval>;
template class RobotOutcomes<RatFun>;

}  // namespace mrsc
