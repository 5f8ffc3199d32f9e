// Method 1 (Fig. 4.4, Section 4.2.2): maps every observation of a task state to every action that can
// take one of its edges; with --alpha only the pairs more likely than alpha to be correct (4.2.2.3).
#include "mrsc/synth/DActNoISNoComm.hpp"

#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/synth/ControllerDraft.hpp"
#include "mrsc/synth/RunMeter.hpp"
#include "mrsc/synth/Structure.hpp"
#include "mrsc/verifier/checks/CommunicationSets.hpp"

#include <chrono>
#include <cstdio>

namespace mrsc::synth {
namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

double p_to(const Model& m, StateId u, ActionId a, StateId v) {
  const ActionEffect* e = m.world.P.find(u, a);
  if (!e) return 0.0;
  double p = 0;
  for (const auto& o : e->outcomes)
    if (o.kind == Outcome::Kind::Task && o.target == v) p += o.p.value();
  return p;
}

}  // namespace

mpq_class probability_correct(const Model& model, ObsId x, ActionId a) {
  const std::vector<char> reach = task_reachable(model);
  mpq_class seen = 0, correct = 0;
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s) || !reach[z(s)]) continue;
    const mpq_class o = model.world.O.probability_exact(s, x).exact();
    if (sgn(o) == 0) continue;
    seen += o;
    mpq_class forward = 0;
    if (const ActionEffect* e = model.world.P.find(s, a))
      for (const auto& out : e->outcomes)
        if (out.kind == Outcome::Kind::Task && model.task.is_edge(s, out.target)) forward += out.p.exact();
    correct += o * forward;
  }
  if (sgn(seen) == 0) return 0;
  mpq_class r = correct / seen;
  r.canonicalize();
  return r;
}

std::vector<ActRule> baseline_rules(const Model& model, const BaselineOptions& options, std::vector<Decision>* log) {
  const std::vector<ActRule> all = baseline_act_rules(model);
  std::vector<ActRule> kept;
  Model shown = model;
  shown.controller = Controller{};
  for (const ActRule& r : all) {
    const double pc = probability_correct(model, r.on, r.action).get_d();
    const bool keep = !options.alpha || pc > *options.alpha;
    if (keep) kept.push_back(r);
    if (!log) continue;
    // Which edges the pair came from (Fig. 4.4, line 11), for the record.
    std::string edges;
    for (const TaskEdge& e : model.task.edges) {
      if (model.task.is_terminal(e.from)) continue;
      const double o = model.world.O.probability(e.from, r.on), p = p_to(model, e.from, r.action, e.to);
      if (o > 0 && p > 0)
        edges += std::string(edges.empty() ? "" : "; ") + "(" + model.state_name(e.from) + ", " + model.state_name(e.to) +
                 "): O = " + num(o) + ", P = " + num(p);
    }
    Decision d;
    d.kind = keep ? "baseline" : "alpha";
    d.text = "Fig. 4.4 pairs " + model.obs_name(r.on) + " with " + model.action_name(r.action) + " for task edge " + edges +
             "; probability of being correct " + num(pc) +
             (options.alpha ? (keep ? std::string(" > alpha = ") : std::string(" <= alpha = ")) + num(*options.alpha) +
                                  (keep ? ": kept" : ": dropped")
                            : std::string());
    d.rules.push_back(rule_text(shown, r));
    log->push_back(d);
  }
  return kept;
}

SynthesisResult synthesize_dact_nois_nocomm(const Model& model, const SynthOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SynthesisResult out;
  out.method = Method::DActNoISNoComm;
  const std::vector<ActRule> rules = baseline_rules(model, options.baseline, &out.decisions);
  out.model = with_controller(model, act_only_draft(rules));
  out.evaluator = "none";
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mrsc::synth
