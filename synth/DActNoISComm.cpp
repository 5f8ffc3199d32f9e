// Method 3 (Fig. 4.6, Section 4.2.4): X_a and X_m per task state, the evaluator's pick of one message
// observation per state, the interference graph of Eq. 4.1 coloured by the routine of `mrsc color`,
// and the Act rules of each state rewritten to need its message.
#include "mrsc/synth/DActNoISComm.hpp"

#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/synth/ControllerDraft.hpp"
#include "mrsc/synth/RunMeter.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/Structure.hpp"
#include "mrsc/verifier/checks/Coloring.hpp"
#include "mrsc/verifier/checks/CommunicationSets.hpp"
#include "mrsc/verifier/checks/InterferenceGraph.hpp"
#include "mrsc/verifier/checks/Observability.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

namespace mrsc::synth {
namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

std::string names(const Model& m, const std::vector<StateId>& ss) {
  std::string out;
  for (std::size_t i = 0; i < ss.size(); ++i) out += (i ? ", " : "") + m.state_name(ss[i]);
  return out;
}

std::string obs_set(const Model& m, const std::vector<ObsId>& xs) {
  std::string out = "{";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + m.obs_name(xs[i]);
  return out + "}";
}

// Per task state: the pairs correct there (X_a), where they would fire wrongly (W), X_m.
struct StatePlan {
  std::vector<int> rules;        // baseline rules correct in s
  std::vector<ObsId> action;     // X_a(s), ascending
  std::vector<StateId> wrong;    // states where some rule of s can fire and is not correct
  bool needs = false;            // the state needs a message (Fig. 4.6, line 12)
  std::vector<ObsId> message;    // X_m(s), ascending
  int pick = -1;                 // chosen observation, or -1
};

class Method3 {
public:
  Method3(const Model& model, const SynthOptions& options, Evaluator& evaluator)
      : model_(model), opt_(options), eval_(evaluator), st_(model, options.noise_floor.value_or(0.0)),
        smodel_(structural_model(model, options.noise_floor.value_or(0.0))), reach_(task_reachable(model)) {}

  std::vector<ActRule> base;
  std::vector<StatePlan> plan;
  std::vector<Decision> log;

  void sets() {
    const int S = model_.state_count();
    plan.assign(z(S), {});
    CommunicationPlan figure;
    if (opt_.communication.message_set == MessageSet::Unique) figure = communication_sets(smodel_, base);
    for (StateId s = 0; s < S; ++s) {
      if (model_.task.is_terminal(s) || !reach_[z(s)]) continue;
      StatePlan& p = plan[z(s)];
      for (std::size_t r = 0; r < base.size(); ++r)
        if (rule_correct(model_, st_, base[r].on, base[r].action, s)) {
          p.rules.push_back(static_cast<int>(r));
          p.action.push_back(base[r].on);
          for (StateId w = 0; w < S; ++w)
            if (w != s && reach_[z(w)] && !model_.task.is_terminal(w) && st_.occurs(w, base[r].on) &&
                !rule_correct(model_, st_, base[r].on, base[r].action, w))
              p.wrong.push_back(w);
        }
      std::sort(p.action.begin(), p.action.end());
      p.action.erase(std::unique(p.action.begin(), p.action.end()), p.action.end());
      std::sort(p.wrong.begin(), p.wrong.end());
      p.wrong.erase(std::unique(p.wrong.begin(), p.wrong.end()), p.wrong.end());
      if (opt_.communication.message_set == MessageSet::Unique) {
        const StateCommSets& f = figure.of(s);
        p.needs = !std::includes(f.unique.begin(), f.unique.end(), f.action.begin(), f.action.end());
        p.message = f.message;
      } else {
        p.needs = !p.wrong.empty();
        if (p.needs)
          for (ObsId y : st_.observations(s)) {
            bool elsewhere = false;
            for (StateId w : p.wrong) elsewhere = elsewhere || st_.occurs(w, y);
            if (!elsewhere) p.message.push_back(y);
          }
        std::sort(p.message.begin(), p.message.end());
      }
    }
  }

  // Candidates of s in the order they are tried: most frequent in s first, ties by name (the first is
  // the deterministic pick of `mrsc color`), at most max_candidates.
  std::vector<ObsId> candidates(StateId s) const {
    std::vector<ObsId> c = plan[z(s)].message;
    std::stable_sort(c.begin(), c.end(), [&](ObsId a, ObsId b) {
      const double pa = model_.world.O.probability(s, a), pb = model_.world.O.probability(s, b);
      if (pa != pb) return pa > pb;
      return model_.obs_name(a) < model_.obs_name(b);
    });
    if (c.size() > z(opt_.communication.max_candidates)) c.resize(z(opt_.communication.max_candidates));
    return c;
  }

  // The controller for the current picks, with message[s] the message of state s ("" for none).
  ControllerDraft draft(const std::vector<std::string>& message, const std::vector<std::pair<ObsId, std::string>>& comm) const {
    ControllerDraft d;
    for (const auto& [y, c] : comm) d.comm.push_back({y, c, Probability::one()});
    for (std::size_t r = 0; r < base.size(); ++r) {
      std::vector<StateId> where;
      for (StateId s = 0; s < model_.state_count(); ++s)
        if (std::find(plan[z(s)].rules.begin(), plan[z(s)].rules.end(), static_cast<int>(r)) != plan[z(s)].rules.end()) where.push_back(s);
      if (where.empty()) continue;
      bool plain = false;
      std::vector<std::string> variants;
      for (StateId s : where) {
        if (message[z(s)].empty()) plain = true;
        else if (std::find(variants.begin(), variants.end(), message[z(s)]) == variants.end()) variants.push_back(message[z(s)]);
      }
      DraftAct a;
      a.on = base[r].on;
      a.action = base[r].action;
      if (plain || variants.empty()) {
        d.act.push_back(a);
        continue;
      }
      for (const auto& c : variants) {
        a.needs = {c};
        d.act.push_back(a);
      }
    }
    return d;
  }

  // One temporary message per state while the picks are chosen.
  ControllerDraft temporary(const std::vector<int>& picks) const {
    std::vector<std::string> message(plan.size());
    std::vector<std::pair<ObsId, std::string>> comm;
    for (std::size_t s = 0; s < plan.size(); ++s)
      if (picks[s] >= 0) {
        // One Comm rule per observation: a state that picked an observation already picked reuses its message.
        auto same = std::find_if(comm.begin(), comm.end(), [&](const auto& c) { return c.first == picks[s]; });
        message[s] = same != comm.end() ? same->second : "t" + std::to_string(s);
        if (same == comm.end()) comm.push_back({picks[s], message[s]});
      }
    return draft(message, comm);
  }

  void choose() {
    std::vector<int> picks(plan.size(), -1);
    for (std::size_t s = 0; s < plan.size(); ++s)
      if (plan[s].needs && !plan[s].message.empty()) picks[s] = candidates(static_cast<StateId>(s)).front();
    // One pass of coordinate ascent: each state's candidates with every other state's pick in place.
    for (std::size_t s = 0; s < plan.size(); ++s) {
      if (picks[s] < 0) continue;
      const std::vector<ObsId> cands = candidates(static_cast<StateId>(s));
      Decision d;
      d.kind = "message";
      d.score = "P(success)";
      std::string why;
      const StatePlan& p = plan[s];
      for (int r : p.rules) why += (why.empty() ? "" : ", ") + model_.obs_name(base[z(r)].on) + " -> " + model_.action_name(base[z(r)].action);
      d.text = model_.state_name(static_cast<StateId>(s)) + " needs a message (Fig. 4.6, line 12): its pairs " + why +
               (opt_.communication.message_set == MessageSet::Relative
                    ? " can also fire in " + names(model_, p.wrong) + ", where they are not correct. X_m = " + obs_set(model_, p.message) +
                          " (observations of the state that occur in none of those)."
                    : " are not all unique to it; X_m = X_c = " + obs_set(model_, p.message) + ".");
      // The candidates, then (unless --always-resolve) no message at all, which wins only when strictly
      // better: the evaluator may find that waiting for a message costs more than the aliasing.
      const bool allow_none = !opt_.internal_state.always_resolve;
      int best = 0;
      if (cands.size() == 1 && !allow_none) {
        d.text += " The only candidate is used.";
        d.candidates.push_back({model_.obs_name(cands[0]), 0.0, std::nullopt, true});
        d.score = "";
      } else {
        std::vector<double> score;
        for (ObsId y : cands) {
          std::vector<int> trial = picks;
          trial[s] = y;
          score.push_back(opt_.objective.value(eval_.evaluate(with_controller(model_, temporary(trial)))));
        }
        for (std::size_t i = 1; i < cands.size(); ++i)
          if (score[i] > score[z(best)] && !same_score(score[i], score[z(best)])) best = static_cast<int>(i);
        double none = 0.0;
        if (allow_none) {
          std::vector<int> trial = picks;
          trial[s] = -1;
          none = opt_.objective.value(eval_.evaluate(with_controller(model_, temporary(trial))));
          if (none > score[z(best)] && !same_score(none, score[z(best)])) best = -1;
        }
        for (std::size_t i = 0; i < cands.size(); ++i) d.candidates.push_back({model_.obs_name(cands[i]), score[i], std::nullopt, static_cast<int>(i) == best});
        if (allow_none) d.candidates.push_back({"no message", none, std::nullopt, best < 0});
        d.text += best < 0 ? " The evaluator scores the state better without a message (--always-resolve forces one): none is used."
                           : " Chosen by the evaluator among " + std::to_string(cands.size()) + " candidate" + (cands.size() == 1 ? "" : "s") +
                                 (allow_none ? " and no message." : ".");
      }
      if (best < 0) {
        d.kind = "no-message";
        picks[s] = -1;
        plan[s].pick = -1;
        log.push_back(d);
        continue;
      }
      picks[s] = cands[z(best)];
      plan[s].pick = picks[s];
      log.push_back(d);
    }
  }

  // States that need a message but have no candidate: this class cannot guard their actions.
  void unobservable() {
    const ObservabilityReport rep = observability(smodel_);
    for (std::size_t s = 0; s < plan.size(); ++s) {
      if (!plan[s].needs || !plan[s].message.empty()) continue;
      const StateId st = static_cast<StateId>(s);
      Decision d;
      d.kind = "unobservable";
      d.text = model_.state_name(st) + " needs a message but X_m(" + model_.state_name(st) + ") is empty: " +
               (opt_.communication.message_set == MessageSet::Relative
                    ? "every observation it gives also occurs in one of " + names(model_, plan[s].wrong) + ", where its actions are wrong"
                    : "no observation occurs only in it") +
               ". A DAct-NoIS-Comm controller cannot guard its actions (Section 4.2.4.2); they stay unconditioned.";
      std::vector<StateId> supersets;
      for (const UnobservableGroup& g : rep.unobservable) {
        if (std::find(g.states.begin(), g.states.end(), st) == g.states.end()) continue;
        for (StateId other : g.states)
          if (other != st) supersets.push_back(other);
        supersets.insert(supersets.end(), g.supersets.begin(), g.supersets.end());
      }
      std::sort(supersets.begin(), supersets.end());
      if (!supersets.empty())
        d.text += " It is fundamentally unobservable: every observation it can give can also be made in " + names(model_, supersets) + ".";
      log.push_back(d);
    }
  }

  ControllerDraft colour(Coloring* out_coloring, InterferenceGraph* out_graph) {
    std::vector<PickedObservation> picks;
    for (std::size_t s = 0; s < plan.size(); ++s)
      if (plan[s].pick >= 0) picks.push_back({static_cast<StateId>(s), plan[s].pick});
    CommunicationPlan cp;
    if (opt_.communication.message_set == MessageSet::Unique) {
      cp = communication_sets(smodel_, base);
    } else {
      // Eq. 4.1 over the relative sets, with X_m(s) the chosen observation: x_j's message licenses
      // the actions of the state it was chosen for (docs/synthesis.md).
      cp.by_state.resize(plan.size());
      const auto unique = unique_observations(smodel_);
      for (std::size_t s = 0; s < plan.size(); ++s) {
        cp.by_state[s].unique = unique[s];
        cp.by_state[s].action = plan[s].action;
        if (plan[s].pick >= 0) cp.by_state[s].message = {plan[s].pick};
      }
    }
    // Eq. 4.1 reads occurrence above the noise floor, like every other structural step: with a positive
    // floor, messages may be shared across co-occurrences rarer than the floor (docs/synthesis.md).
    InterferenceGraph g = interference_graph(smodel_, cp, picks);
    Coloring col = opt_.communication.coloring == ColoringKind::Exact ? color_exact(g.graph, opt_.communication.coloring_time_limit)
                                                                       : color_greedy(g.graph);
    std::vector<std::string> message(plan.size());
    std::vector<std::pair<ObsId, std::string>> comm;
    for (int c = 0; c < col.colors; ++c)
      for (std::size_t k = 0; k < g.vertices.size(); ++k)
        if (col.color[k] == c) comm.push_back({g.vertices[k].obs, "c" + std::to_string(c)});
    for (std::size_t s = 0; s < plan.size(); ++s)
      if (plan[s].pick >= 0)
        for (std::size_t k = 0; k < g.vertices.size(); ++k)
          if (g.vertices[k].obs == plan[s].pick) message[s] = "c" + std::to_string(col.color[k]);
    *out_coloring = col;
    *out_graph = g;
    return draft(message, comm);
  }

private:
  const Model& model_;
  const SynthOptions& opt_;
  Evaluator& eval_;
  TaskStructure st_;
  Model smodel_;
  std::vector<char> reach_;
};

}  // namespace

SynthesisResult synthesize_dact_nois_comm(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  const RunMeter meter(evaluator);
  SynthesisResult out;
  out.method = Method::DActNoISComm;
  Method3 m3(model, options, evaluator);
  m3.base = baseline_rules(model, options.baseline, &out.decisions);
  m3.sets();

  std::vector<StateId> fine;
  for (StateId s = 0; s < model.state_count(); ++s)
    if (!m3.plan[z(s)].rules.empty() && !m3.plan[z(s)].needs) fine.push_back(s);
  if (!fine.empty())
    out.decisions.push_back({"no-message",
                             "No message needed in " + names(model, fine) +
                                 (options.communication.message_set == MessageSet::Relative
                                      ? ": their pairs fire in no state where they are wrong (X_m = {})."
                                      : ": X_a(s) ⊆ X_c(s), so X_m(s) = {} (Fig. 4.6, line 12)."),
                             {}, "", {}});
  m3.choose();
  m3.unobservable();
  Coloring col;
  InterferenceGraph g;
  const ControllerDraft draft = m3.colour(&col, &g);
  out.decisions.insert(out.decisions.end(), m3.log.begin(), m3.log.end());
  out.model = with_controller(model, draft);

  Decision dc;
  dc.kind = "coloring";
  dc.text = "Eq. 4.1 interference graph over the " + std::to_string(g.vertices.size()) + " chosen observations: " +
            std::to_string(g.graph.edge_count()) + " edges; " +
            (options.communication.coloring == ColoringKind::Exact ? "exact DSATUR" : "greedy smallest-last") + " colouring with " +
            std::to_string(col.colors) + " message" + (col.colors == 1 ? "" : "s") + " (clique lower bound " +
            std::to_string(col.lower_bound) + (col.proved_optimal ? ", optimal" : "") + (col.timed_out ? ", search timed out" : "") + ").";
  for (const CommRule& r : out.model.controller->comm) dc.rules.push_back(rule_text(out.model, r));
  out.decisions.push_back(dc);
  Decision da;
  da.kind = "act-rewrite";
  da.text = "Fig. 4.6, lines 25-28: each state's Act rules need the message of its chosen observation; a pair that is also "
            "correct in a state without a message stays unconditioned.";
  for (const ActRule& r : out.model.controller->act)
    if (!r.needs.empty()) da.rules.push_back(rule_text(out.model, r));
  out.decisions.push_back(da);
  for (std::size_t r = 0; r < m3.base.size(); ++r) {
    bool used = false;
    for (const ActRule& a : out.model.controller->act) used = used || (a.on == m3.base[r].on && a.action == m3.base[r].action);
    if (!used) {
      Model tmp = model;
      tmp.controller = Controller{};
      out.decisions.push_back({"prune", "The baseline rule is correct in no reachable task state once observations at or below the noise floor " +
                                            num(options.noise_floor.value_or(0.0)) + " are ignored; it is left out.",
                               {rule_text(tmp, m3.base[r])}, "", {}});
    }
  }

  out.evaluation = evaluator.evaluate(out.model);
  out.evaluator = evaluator.describe();
  meter.stop(out, evaluator);
  return out;
}

}  // namespace mrsc::synth
