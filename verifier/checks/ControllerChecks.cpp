// Assembles the controller findings (verifier/checks/ControllerChecks.hpp) from the static analysis
// (ControllerReach, Aliasing, DeadEnds) and, when it can be built, the exact chain.
#include "mrsc/verifier/checks/ControllerChecks.hpp"
#include "mrsc/verifier/checks/PopulationChecks.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/checks/ControllerReach.hpp"
#include "mrsc/verifier/checks/DeadEnds.hpp"
#include "mrsc/verifier/checks/Text.hpp"

#include <algorithm>

namespace mrsc {

namespace T = checks_text;

namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

std::vector<StateId> states_where(const Model& m, const ControllerReach& reach, ObsId x) {
  std::vector<StateId> out;
  for (StateId s = 0; s < m.state_count(); ++s)
    if (reach.task_reachable[z(s)] && !m.task.is_terminal(s) && m.world.O.probability_exact(s, x).exact() > 0) out.push_back(s);
  return out;
}

void check_class(const Model& m, const ControllerReport& rep, std::vector<Finding>& out) {
  const Controller& c = *m.controller;
  if (!rep.declared || *rep.declared == rep.derived) return;
  Finding f;
  f.severity = Severity::Warning;
  f.code = "class-mismatch";
  f.loc = c.declared_loc;
  std::vector<std::string> why;
  auto axis = [&](bool declared, bool derived, const char* yes, const char* no, const std::string& reason) {
    if (declared == derived) return;
    why.push_back(derived ? std::string(yes) + " because " + reason : std::string(no) + " because no rule makes it " + yes);
  };
  axis(rep.declared->probabilistic, rep.derived.probabilistic, "PAct", "DAct", rep.reasons.probabilistic);
  axis(rep.declared->internal_state, rep.derived.internal_state, "IS", "NoIS", rep.reasons.internal_state);
  axis(rep.declared->communication, rep.derived.communication, "Comm", "NoComm", rep.reasons.communication);
  f.message = "the declared class " + rep.declared->str() + " does not match the rules, which make the controller " +
              rep.derived.str() + " (Section 3.5): " + T::join(why, " and ") + ".";
  out.push_back(std::move(f));
}

template <class Rule>
void never_fires(const Model& m, const ControllerReach& reach, const Rule& rule, const RuleReach& rr, int k,
                 const std::string& kind_rules, const std::vector<Rule>& list, std::vector<Finding>& out) {
  NeverFires why = rr.never[z(k)];
  if (why == NeverFires::No) return;
  const Controller& c = *m.controller;
  Finding f;
  f.severity = why == NeverFires::ZeroProbability ? Severity::Note : Severity::Warning;
  f.code = "unreachable-rule";
  f.loc = rule.loc;
  f.rules = {rule_text(m, rule)};
  f.observations = {rule.on};
  std::string reason;
  switch (why) {
    case NeverFires::No: break;
    case NeverFires::ZeroProbability: reason = "its probability is 0"; break;
    case NeverFires::Shadowed:
      reason = "the earlier " + kind_rules + " rule " + rule_text(m, list[z(rr.shadowed_by[z(k)])]) +
               " matches whenever it does and always fires first (rules are evaluated in order, with fall-through)";
      break;
    case NeverFires::ObservationNeverOccurs:
      reason = m.obs_name(rule.on) + " occurs in no task state reachable from the start";
      break;
    case NeverFires::IStateNeverHeld: {
      IStateId in = kAnyIState;
      if constexpr (requires { rule.in; }) in = rule.in;
      f.istates = {in};
      f.states = states_where(m, reach, rule.on);
      if (!reach.istate_held[z(in)])
        reason = "internal state " + c.istates.name(in) + " is never reached (from " + c.istates.name(c.initial) +
                 ", no IState rule that can fire leads to it)";
      else
        reason = "no robot can be in internal state " + c.istates.name(in) + " in a state where " + m.obs_name(rule.on) +
                 " occurs (" + T::states_and(m, f.states) + ")";
      break;
    }
    case NeverFires::MessageNeverSent:
    case NeverFires::TooFewRobots: {
      if constexpr (requires { rule.needs; }) {
        f.messages = rule.needs;
        f.actions = {rule.action};
        f.states = states_where(m, reach, rule.on);
        if (why == NeverFires::TooFewRobots) {
          reason = "it needs " + T::message_set(c, rule.needs) + " in the same round, and with " + std::to_string(m.robots) +
                   (m.robots == 1 ? " robot" : " robots") +
                   " there are not enough senders (each robot sends at most one message a round, and the acting robot "
                   "itself observes " + m.obs_name(rule.on) + ")";
        } else {
          std::vector<MessageId> missing;
          for (MessageId msg : rule.needs) {
            bool anywhere = false;
            for (StateId s : f.states)
              if (reach.sendable[z(s)][z(msg)]) anywhere = true;
            if (!anywhere) missing.push_back(msg);
          }
          if (!missing.empty())
            reason = "it needs " + T::message_set(c, rule.needs) + ", and " +
                     (missing.size() == 1 ? c.messages.name(missing.front()) + " is" : T::message_set(c, missing) + " are") +
                     " never sent in a state where " + m.obs_name(rule.on) + " occurs (" + T::states_or(m, f.states) + ")";
          else
            reason = "it needs " + T::message_set(c, rule.needs) + ", and in every state where " + m.obs_name(rule.on) +
                     " occurs (" + T::states_and(m, f.states) + ") one of them is never sent";
        }
      }
      break;
    }
  }
  f.message = f.rules.front() + " can never fire: " + reason + ".";
  out.push_back(std::move(f));
}

// The outcome of a in s without naming s: "gives fail with 1", "is not listed there (world.unlisted: fail)".
std::string effect_phrase(const Model& m, StateId s, ActionId a) {
  const ActionEffect* e = m.world.P.find(s, a);
  if (!e) return std::string("is not listed there and world.unlisted is ") + (m.world.P.unlisted == UnlistedPolicy::Fail ? "fail" : "stay");
  std::vector<std::string> parts;
  for (const auto& o : e->outcomes) {
    if (o.p.is_zero()) continue;
    std::string t = o.kind == Outcome::Kind::Fail ? "fail" : o.kind == Outcome::Kind::Stay ? "stay" : m.state_name(o.target);
    if (o.kind == Outcome::Kind::Task && o.target != s && !m.task.is_edge(s, o.target)) t += " (not a child: incorrect execution)";
    parts.push_back(t + " with " + o.p.text());
  }
  return "gives " + T::join(parts, " and ");
}

// Aliasing cases become one finding per rule and kind of outcome: the states s_i that share the same
// guard and the same effect are listed together (AliasingReport keeps them one by one).
void aliasing_findings(const Model& m, const AliasingReport& ar, std::vector<Finding>& out) {
  const Controller& c = *m.controller;
  struct Group {
    Finding f;
    int rule = -1;
    std::string key, what_tail;
  };
  std::vector<Group> groups;
  for (const AliasingCase& a : ar.cases) {
    const ActRule& r = c.act[z(a.rule)];
    Finding f;
    f.loc = r.loc;
    f.rules = {rule_text(m, r)};
    f.related_states = a.correct_states;
    f.observations = {a.obs};
    f.actions = {a.action};
    if (a.istate_guard) f.istates = {r.in};
    f.messages = r.needs;
    const std::string effect = std::string(a.can_fail ? "it can fail: " : "it does nothing: ") + m.action_name(a.action) + " " +
                               effect_phrase(m, a.wrong_state, a.action);
    std::string tail;
    if (a.correct_states.empty()) {
      f.severity = a.can_fail ? Severity::Warning : Severity::Note;
      f.code = "wrong-action";
      tail = effect + "; and " + m.action_name(a.action) + " is correct in no state where the rule fires.";
    } else {
      std::vector<std::string> guards, leaks;
      if (a.istate_guard) {
        const std::string how = a.istate_exact    ? "on the exact chain"
                                : a.istate_lumped ? "on the exact chain, which counts it together with internal states that act alike from there on"
                                                  : "by the static analysis";
        if (a.istate_holds)
          guards.push_back("internal state " + c.istates.name(r.in) + " (no robot observing " + m.obs_name(a.obs) +
                           " there can be in it, " + how + ")");
        else
          leaks.push_back("it names internal state " + c.istates.name(r.in) + ", but a robot observing " + m.obs_name(a.obs) +
                          " there can be in it (" + how + (a.istate_exact || a.istate_lumped ? "" : "; the exact chain was not built") + ")");
      }
      if (!r.needs.empty()) {
        if (a.messages_hold) {
          if (!a.unsendable.empty())
            guards.push_back((a.unsendable.size() == 1 ? "message " + c.messages.name(a.unsendable.front())
                                                       : "messages " + T::message_set(c, a.unsendable)) +
                             " (never sent there)");
          else
            guards.push_back("messages " + T::message_set(c, r.needs) + " (with " + std::to_string(m.robots) +
                             (m.robots == 1 ? " robot" : " robots") + " they cannot all be received there)");
        } else {
          leaks.push_back("it needs " + T::message_set(c, r.needs) + ", but " + (r.needs.size() == 1 ? "it" : "they") +
                          " can also be sent there");
        }
      }
      if (a.guarded()) {
        f.severity = Severity::Note;
        f.code = "guarded-aliasing";
        tail = effect + ". Guarded by " + T::join(guards, " and ") + ".";
      } else {
        f.severity = a.can_fail ? Severity::Warning : Severity::Note;
        f.code = "troublesome-aliasing";
        tail = effect + ". " +
               (leaks.empty() ? std::string("Nothing guards it: the rule has internal state * and needs no message.")
                              : "Not guarded: " + T::join(leaks, "; and ") + ".");
      }
    }
    std::string key = std::to_string(a.rule) + "|" + f.code + "|" + tail;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.key == key; });
    if (it == groups.end()) {
      groups.push_back(Group{std::move(f), a.rule, key, tail});
      it = groups.end() - 1;
    }
    it->f.states.push_back(a.wrong_state);
  }
  for (Group& g : groups) {
    Finding& f = g.f;
    const ActRule& r = c.act[z(g.rule)];
    std::vector<StateId> all = f.states;
    all.insert(all.end(), f.related_states.begin(), f.related_states.end());
    std::sort(all.begin(), all.end());
    const std::string there = T::states_and(m, f.states);
    if (f.code == "wrong-action") {
      f.message = f.rules.front() + " can fire in " + there + ", where " + m.action_name(r.action) + " is not correct: " + g.what_tail;
    } else {
      f.message = std::string(f.code == "troublesome-aliasing" ? "troublesome perceptual aliasing (Sections 4.2.2.3, 4.2.3.3): "
                                                               : "perceptual aliasing, guarded: ") +
                  m.obs_name(r.on) + " occurs in " + T::states_and(m, all) + ", and " + f.rules.front() + " does " +
                  m.action_name(r.action) + ", which is correct in " + T::states_and(m, f.related_states) + " but not in " +
                  there + ", where " + g.what_tail;
    }
    out.push_back(std::move(f));
  }
}

void progress_findings(const Model& m, const ControllerReach& reach, const TaskProgress& p, std::vector<Finding>& out) {
  for (std::size_t k = 0; k < m.task.edges.size(); ++k) {
    const TaskEdge& e = m.task.edges[k];
    if (!reach.task_reachable[z(e.from)] || p.edge_at_start[k] || p.edge_mid_round[k]) continue;
    Finding f;
    f.severity = Severity::Warning;
    f.code = "untakeable-edge";
    f.loc = e.loc;
    f.states = {e.from, e.to};
    f.message = "no rule can take the task edge (" + m.state_name(e.from) + ", " + m.state_name(e.to) +
                "): no action a robot can choose has P(" + m.state_name(e.from) + ", a, " + m.state_name(e.to) + ") > 0.";
    out.push_back(std::move(f));
  }
  for (StateId s : p.dead_ends) {
    Finding f;
    f.severity = p.success_possible ? Severity::Warning : Severity::Error;
    f.code = "dead-end";
    f.loc = static_cast<std::size_t>(s) < m.world.state_loc.size() ? m.world.state_loc[z(s)] : SourceLoc{};
    f.states = {s};
    bool any = std::find(reach.choosable[z(s)].begin(), reach.choosable[z(s)].end(), 1) != reach.choosable[z(s)].end();
    bool mid = false;
    for (std::size_t k = 0; k < m.task.edges.size(); ++k)
      if (m.task.edges[k].from == s && p.edge_mid_round[k]) mid = true;
    f.message = "the task is stuck in " + m.state_name(s) + ": " +
                (any ? "no action a robot can choose there moves the task to a child"
                     : "no Act rule can fire there") +
                ", so a round that starts in " + m.state_name(s) + " leaves it in " + m.state_name(s) + " or fails" +
                (mid ? " (it can only be crossed in the middle of a round, by actions chosen in an earlier state)" : "") +
                (p.success_possible ? "." : "; no path of takeable task edges leads from the start to a terminal state: the task can never succeed.");
    out.push_back(std::move(f));
  }
}

// certain: the chain facts were decided exactly (rationals), or the static analysis already proves
// that the task can never succeed. Otherwise "no success" may be a double underflow, and says so.
void chain_findings(const Model& m, const StuckReport& sr, bool exact, bool static_never, std::vector<Finding>& out) {
  const std::string robots = std::to_string(m.robots) + (m.robots == 1 ? " robot" : " robots");
  const bool never = !sr.success_reachable;
  const bool certain = exact || static_never;
  const std::string caveat =
      " (decided on the chain in double precision, where a probability below about 1e-308 becomes 0: with " + robots +
      " a tiny probability may have underflowed)";
  const std::string never_text =
      certain ? "; no round ever ends in success: the task can never succeed." : "; no round ends in success with a positive probability" + caveat + ".";
  for (const StuckClass& sc : sr.classes) {
    Finding f;
    f.severity = never && certain ? Severity::Error : Severity::Warning;
    f.code = "stuck-class";
    f.states = sc.task_states;
    f.witness = sc.witness;
    f.message = "with " + robots + " a trial can get stuck forever: " + std::to_string(sc.members.size()) +
                " chain state" + (sc.members.size() == 1 ? "" : "s") + " in task state" + (sc.task_states.size() == 1 ? " " : "s ") +
                T::states_and(m, sc.task_states) + (sc.members.size() == 1 ? " forms" : " form") +
                " a closed class (a bottom strongly connected component that is not absorbing), reached from the start in " +
                std::to_string(sc.witness.size() - 1) + " round" + (sc.witness.size() == 2 ? "" : "s") +
                (never ? never_text : exact ? std::string(".") : caveat + ".");
    out.push_back(std::move(f));
  }
  if (sr.total_classes > static_cast<int>(sr.classes.size())) {
    Finding f;
    f.severity = Severity::Note;
    f.code = "stuck-class";
    f.message = std::to_string(sr.total_classes - static_cast<int>(sr.classes.size())) + " more closed classes are not listed.";
    out.push_back(std::move(f));
  }
  if (never && sr.total_classes == 0) {
    Finding f;
    f.severity = certain ? Severity::Error : Severity::Warning;
    f.code = "never-succeeds";
    f.message = "with " + robots + " no round of any trial ends in success" +
                (certain ? std::string(" (exact chain): the task can never succeed.") : caveat + ".");
    out.push_back(std::move(f));
  }
}

}  // namespace

ClassReasons class_reasons(const Model& m) {
  ClassReasons r;
  const Controller& c = *m.controller;
  for (const auto& a : c.act)
    if (!a.p.is_zero() && !a.p.is_one()) {
      r.probabilistic = rule_text(m, a) + " has 0 < p < 1";
      break;
    }
  for (const auto& s : c.istate)
    if (!s.p.is_zero()) {
      r.internal_state = rule_text(m, s) + " has p > 0";
      break;
    }
  for (const auto& s : c.comm)
    if (!s.p.is_zero()) {
      r.communication = rule_text(m, s) + " has p > 0";
      break;
    }
  if (r.communication.empty())
    for (const auto& a : c.act)
      if (!a.needs.empty()) {
        r.communication = rule_text(m, a) + " needs a message";
        break;
      }
  return r;
}

ControllerReport check_controller(const Model& model, const ControllerCheckOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller");
  const Controller& c = *model.controller;
  ControllerReport rep;
  rep.derived = classify(c);
  rep.declared = c.declared;
  rep.reasons = class_reasons(model);
  // A population world's actions are role switches judged on allocations: the static analysis of
  // task edges taken by single actions does not apply; its aliasing checks and the chain's do.
  const bool population = model.population.has_value();
  ControllerReach reach = population ? ControllerReach{} : controller_reach(model);

  std::optional<AbsorbingChain<double>> chain;
  if (options.use_chain) {
    try {
      // The lumped chain first: it is the small one, and when nothing lumps it is the whole answer.
      BuildOptions bo;
      bo.max_states = options.max_states;
      bo.stop = options.stop;
      chain = build_chain<double>(model, bo);
      rep.chain.lumped = !chain->representative.empty();
      if (rep.chain.lumped) {
        // Where it does lump, the chain per internal state decides the guards exactly, if it is cheap.
        BuildOptions plain;
        plain.lump = false;
        plain.max_states = std::min(options.max_states, options.unlumped_max_states);
        plain.max_transitions = options.unlumped_max_transitions;
        plain.stop = options.stop;
        try {
          chain = build_chain<double>(model, plain);
          rep.chain.lumped = false;
        } catch (const LimitError&) {
          // keep the lumped one; the summary says so
        }
      }
    } catch (const LimitError& e) {
      // --max-states, or the memory guard; without the "error: " of the exception's own text.
      std::string why = e.what();
      rep.chain.skipped = why.rfind("error: ", 0) == 0 ? why.substr(7) : why;
    } catch (const std::bad_alloc&) {
      rep.chain.skipped = "building the chain ran out of memory";
    }
  } else {
    rep.chain.skipped = "not requested";
  }
  std::vector<std::vector<char>> chain_start;
  if (chain) {
    rep.chain.built = true;
    rep.chain.states = chain->size();
    rep.chain.transitions = chain->transition_count();
    chain_start = chain_round_start_istates(model, *chain);
  }

  auto& out = rep.findings;
  check_class(model, rep, out);
  TaskProgress progress;
  progress.success_possible = true;  // unknown statically in a population world: the chain decides
  if (!population) {
    rep.aliasing = find_aliasing(model, reach, chain ? &chain_start : nullptr);
    for (std::size_t k = 0; k < c.istate.size(); ++k) never_fires(model, reach, c.istate[k], reach.istate, static_cast<int>(k), "IState", c.istate, out);
    for (std::size_t k = 0; k < c.comm.size(); ++k) never_fires(model, reach, c.comm[k], reach.comm, static_cast<int>(k), "Comm", c.comm, out);
    for (std::size_t k = 0; k < c.act.size(); ++k) never_fires(model, reach, c.act[k], reach.act, static_cast<int>(k), "Act", c.act, out);
    aliasing_findings(model, rep.aliasing, out);
    progress = task_progress(model, reach);
    progress_findings(model, reach, progress, out);
  } else {
    for (auto& f : check_population(model))
      if (f.code == "troublesome-aliasing") out.push_back(std::move(f));
  }

  if (chain) {
    StuckReport sr = stuck_classes(model, *chain, options.max_stuck_classes);
    // A negative answer from doubles is confirmed on the rationals when that is cheap, and possible:
    // sums within the file's 1e-9 tolerance but not exactly 1 have no exact chain (its rounds would
    // not sum to 1), so the double answer stays, with its caveat and a note saying why.
    const bool negative = sr.total_classes > 0 || !sr.success_reachable;
    const std::optional<InputError> inexact = negative ? inexact_distribution(model) : std::nullopt;
    if (inexact) {
      Finding f;
      f.severity = Severity::Note;
      f.code = "not-confirmed-exactly";
      f.loc = inexact->loc();
      f.message = "the chain's answer was not confirmed in exact rationals: " + inexact->message().substr(inexact->message().find(": ") + 2) +
                  ". The double-precision answer stands, with its caveat.";
      out.push_back(std::move(f));
    }
    if (negative && !inexact && chain->size() <= options.exact_confirm_max_states &&
        model.robots <= options.exact_confirm_max_robots) {
      try {
        BuildOptions bo;
        bo.max_states = options.max_states;
        bo.lump = rep.chain.lumped;  // the same chain, in rationals
        bo.stop = options.stop;
        AbsorbingChain<mpq_class> q = build_chain<mpq_class>(model, bo);
        sr = stuck_classes(model, q, options.max_stuck_classes);
        rep.chain.exact = true;
      } catch (const LimitError&) {
        // keep the double answer, with its caveat
      }
    }
    rep.chain.closed_classes = sr.total_classes;
    rep.chain.success_reachable = sr.success_reachable;
    chain_findings(model, sr, rep.chain.exact, !progress.success_possible, out);
  } else if (options.use_chain) {
    Finding f;
    f.severity = Severity::Note;
    f.code = "chain-skipped";
    f.message = "the exact chain was not built (" + rep.chain.skipped +
                "): the chain-based checks (stuck classes with witnesses, internal-state guards on reachable count vectors) "
                "were skipped; the static checks above still hold.";
    out.push_back(std::move(f));
  }
  return rep;
}

}  // namespace mrsc
