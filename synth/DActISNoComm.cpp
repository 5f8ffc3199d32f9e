// Method 2 (Fig. 4.5, Section 4.2.3). The internal states form a tree: each value m' = (m, z) is entered
// from m on observation z. Along a task path the value a robot holds once it has seen everything is
// determined by the tree (the first trigger of the current value that occurs, repeatedly), so adding a
// transition "projects forward" by itself; the IState and Act rules are regenerated from the tree.
#include "mrsc/synth/DActISNoComm.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/synth/ControllerDraft.hpp"
#include "mrsc/synth/RunMeter.hpp"
#include "mrsc/synth/DActNoISNoComm.hpp"
#include "mrsc/synth/Structure.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

namespace mrsc::synth {
namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

// A value of the internal state: entered from `parent` on `trigger` (the root, m0, has neither).
struct Node {
  int parent = -1;
  ObsId trigger = -1;
  int origin = 0;  // the node this one was created as (itself, or the node a projection copied)
};

using Path = std::vector<StateId>;

// A candidate trigger: the observation and the first state after the aliased one where it occurs.
struct RawCandidate {
  ObsId obs = -1;
  int first = -1;  // position on the path
  StateId at = -1; // p[first]
  double o = 0.0;  // O(p[first], obs)
  double score = 0.0, tiebreak = 0.0;
};

// A decision kept with node ids, written out once the values have their final names.
struct Pending {
  std::string kind;  // aliasing, branch, unresolved
  int rule = -1;     // baseline rule (aliasing)
  StateId wrong = -1, correct = -1, branch = -1, target = -1;
  int from = -1, created = -1;  // nodes
  std::vector<RawCandidate> candidates;
  int chosen = -1;
  double keep_score = 0.0;  // "kept": P(reach target) without a new transition
  std::string why;
};

class Planner {
public:
  Planner(const Model& model, const TaskStructure& st, std::vector<ActRule> base, std::vector<Path> paths)
      : model_(model), st_(st), base_(std::move(base)), paths_(std::move(paths)) {}

  const std::vector<ActRule>& base() const { return base_; }
  const std::vector<Path>& paths() const { return paths_; }
  const TaskStructure& structure() const { return st_; }

  // The value held at each position of the path (the terminal position repeats the last one), and
  // whether two triggers of one value occur in the same state somewhere (robots could split).
  std::vector<int> phases(const std::vector<Node>& nodes, const Path& p, bool* ambiguous = nullptr) const {
    std::vector<int> out(p.size(), 0);
    int node = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (!model_.task.is_terminal(p[k])) {
        for (std::size_t step = 0; step < nodes.size(); ++step) {
          int next = -1, count = 0;
          for (std::size_t c = 1; c < nodes.size(); ++c)
            if (nodes[c].parent == node && st_.occurs(p[k], nodes[c].trigger)) {
              if (next < 0) next = static_cast<int>(c);
              ++count;
            }
          if (count > 1 && ambiguous) *ambiguous = true;
          if (next < 0) break;
          node = next;
        }
      }
      out[k] = node;
    }
    return out;
  }

  bool correct(const ActRule& r, StateId s) const { return rule_correct(model_, st_, r.on, r.action, s); }

  // The tree with the transition (from, z) added, "projected forward" (Fig. 4.5, line 8): on every path
  // where the new value is entered, the values the robots used to move on to from `from` afterwards
  // are copied (with everything below them) under the new value, so that the rest of the path keeps
  // its transitions. The originals stay for paths that never see z; values no path reaches are dropped
  // when the rules are written.
  std::vector<Node> add_transition(const std::vector<Node>& nodes, int from, ObsId trigger, int* created) const {
    std::vector<std::vector<int>> before;
    for (const Path& p : paths_) before.push_back(phases(nodes, p));
    std::vector<Node> out = nodes;
    const int fresh = static_cast<int>(out.size());
    out.push_back({from, trigger, fresh});
    if (created) *created = fresh;
    std::set<int> copied;
    for (std::size_t q = 0; q < paths_.size(); ++q) {
      const std::vector<int> now = phases(out, paths_[q]);
      std::size_t k = 0;
      while (k < now.size() && now[k] != fresh) ++k;
      for (std::size_t t = k + 1; t < now.size(); ++t) {
        const int c = before[q][t];
        if (c != from && c < fresh && out[z(c)].parent == from) {
          if (copied.insert(c).second) copy_subtree(out, c, fresh);
          break;
        }
      }
    }
    return out;
  }

  // Values of the tree reached on some path.
  int reached(const std::vector<Node>& nodes) const {
    std::set<int> seen;
    for (const Path& p : paths_)
      for (int n : phases(nodes, p)) seen.insert(n);
    return static_cast<int>(seen.size());
  }

  // Final names: m0 for the root, then m1, m2 ... in order of first appearance along the paths.
  std::vector<std::string> names(const std::vector<Node>& nodes) const {
    std::vector<std::string> name(nodes.size());
    int next = 0;
    name[0] = "m" + std::to_string(next++);
    for (const Path& p : paths_)
      for (int n : phases(nodes, p))
        if (name[z(n)].empty()) name[z(n)] = "m" + std::to_string(next++);
    return name;
  }

  ControllerDraft draft(const std::vector<Node>& nodes) const {
    const std::vector<std::string> name = names(nodes);
    const bool stateless = reached(nodes) == 1;
    ControllerDraft d;
    // IState rules in the order of the values they enter.
    std::vector<std::pair<int, std::size_t>> order;
    for (std::size_t c = 1; c < nodes.size(); ++c)
      if (!name[c].empty()) order.push_back({std::stoi(name[c].substr(1)), c});
    std::sort(order.begin(), order.end());
    for (const auto& [number, c] : order) d.istate.push_back({name[z(nodes[c].parent)], nodes[c].trigger, name[c], Probability::one()});
    std::set<std::tuple<ObsId, int, ActionId>> seen;
    for (const Path& p : paths_) {
      const std::vector<int> ph = phases(nodes, p);
      for (std::size_t k = 0; k + 1 < p.size(); ++k)
        for (const ActRule& r : base_) {
          if (!correct(r, p[k]) || !seen.insert({r.on, ph[k], r.action}).second) continue;
          DraftAct a;
          a.on = r.on;
          a.in = stateless ? "*" : name[z(ph[k])];
          a.action = r.action;
          d.act.push_back(a);
        }
    }
    return d;
  }

private:
  // Appends a copy of c's subtree under `parent`, in depth-first preorder, with an explicit stack (the
  // tree is as deep as --max-istates allows).
  static void copy_subtree(std::vector<Node>& nodes, int c, int parent) {
    std::vector<std::pair<int, int>> stack{{c, parent}};  // (original node, parent of its copy)
    while (!stack.empty()) {
      const auto [node, under] = stack.back();
      stack.pop_back();
      const int copy = static_cast<int>(nodes.size());
      nodes.push_back({under, nodes[z(node)].trigger, nodes[z(node)].origin});
      std::vector<int> children;
      for (std::size_t d = 0; d < z(copy); ++d)
        if (nodes[d].parent == node) children.push_back(static_cast<int>(d));
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.emplace_back(*it, copy);
    }
  }

  const Model& model_;
  const TaskStructure& st_;
  std::vector<ActRule> base_;
  std::vector<Path> paths_;
};

class Method2 {
public:
  Method2(const Model& model, const SynthOptions& options, Evaluator& evaluator, const Planner& planner)
      : model_(model), opt_(options.internal_state), eval_(evaluator), pl_(planner) {}

  std::vector<Node> nodes{Node{}};
  std::vector<Pending> pending;

  // Scores every candidate trigger from `from` by P(reach target) ("correct task execution up to s_j",
  // Fig. 4.5, line 7); ties go to the observation seen most often where it first occurs (robots then
  // take the transition soonest), then to the order of first occurrence. P(success) is recorded too.
  // With allow_keep, the controller as it is competes too and wins only when strictly better (-1).
  int choose(std::vector<RawCandidate>& cands, int from, StateId target, bool allow_keep, double* keep_score) {
    int best = -1;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const std::vector<Node> trial = pl_.add_transition(nodes, from, cands[i].obs, nullptr);
      const Evaluation e = eval_.evaluate(with_controller(model_, pl_.draft(trial)));
      cands[i].score = e.reach.at(z(target));
      cands[i].tiebreak = e.p_success;
      if (best < 0) {
        best = static_cast<int>(i);
        continue;
      }
      const RawCandidate& b = cands[z(best)];
      if (same_score(cands[i].score, b.score) ? cands[i].o > b.o : cands[i].score > b.score) best = static_cast<int>(i);
    }
    if (allow_keep) {
      const Evaluation e = eval_.evaluate(with_controller(model_, pl_.draft(nodes)));
      *keep_score = e.reach.at(z(target));
      if (*keep_score > cands[z(best)].score && !same_score(*keep_score, cands[z(best)].score)) return -1;
    }
    return best;
  }

  // Keeps the max_candidates most frequent (highest O where they first occur), then restores the order
  // of first occurrence along the path, which is also the tie-break order.
  void cap(std::vector<RawCandidate>& cands) const {
    if (cands.size() <= z(opt_.max_candidates)) return;
    std::vector<RawCandidate> sorted = cands;
    std::stable_sort(sorted.begin(), sorted.end(), [](const RawCandidate& a, const RawCandidate& b) { return a.o > b.o; });
    sorted.resize(z(opt_.max_candidates));
    std::stable_sort(sorted.begin(), sorted.end(), [](const RawCandidate& a, const RawCandidate& b) {
      return std::tie(a.first, a.obs) < std::tie(b.first, b.obs);
    });
    cands = sorted;
  }

  // Observations that occur at a position in (after, upto] and at no position <= after of the path.
  std::vector<RawCandidate> between(const Path& p, int after, int upto, int from) const {
    std::vector<RawCandidate> out;
    std::set<ObsId> taken;
    for (std::size_t c = 1; c < nodes.size(); ++c)
      if (nodes[c].parent == from) taken.insert(nodes[c].trigger);
    for (int k = after + 1; k <= upto; ++k) {
      if (model_.task.is_terminal(p[z(k)])) break;
      for (ObsId x : pl_.structure().observations(p[z(k)])) {
        if (taken.count(x)) continue;
        bool earlier = false;
        for (int a = 0; a <= after && !earlier; ++a) earlier = pl_.structure().occurs(p[z(a)], x);
        if (earlier) continue;
        taken.insert(x);
        out.push_back({x, k, p[z(k)], model_.world.O.probability(p[z(k)], x)});
      }
    }
    return out;
  }

  bool full() const { return pl_.reached(nodes) >= opt_.max_istates; }

  // Step 3 (Fig. 4.5, lines 5-9) on one path. Returns whether a transition was added.
  bool aliasing(const Path& p) {
    bool changed = false;
    for (int j = 0; j + 1 < static_cast<int>(p.size()); ++j)
      for (std::size_t r = 0; r < pl_.base().size(); ++r) {
        const ActRule& rule = pl_.base()[r];
        if (!pl_.correct(rule, p[z(j)])) continue;
        for (int guard = 0; guard < 8; ++guard) {
          const std::vector<int> ph = pl_.phases(nodes, p);
          int wrong = -1;
          for (int i = 0; i < j; ++i)
            if (pl_.structure().occurs(p[z(i)], rule.on) && !pl_.correct(rule, p[z(i)]) && ph[z(i)] == ph[z(j)]) wrong = i;
          if (wrong < 0) break;
          Pending d;
          d.rule = static_cast<int>(r);
          d.wrong = p[z(wrong)];
          d.correct = p[z(j)];
          d.from = ph[z(j)];
          d.target = p[z(j) + 1];
          if (full()) {
            d.kind = "unresolved";
            d.why = "the limit of " + std::to_string(opt_.max_istates) + " internal state values (--max-istates) is reached";
            note(d);
            break;
          }
          d.candidates = between(p, wrong, j, ph[z(j)]);
          if (d.candidates.empty()) {
            d.kind = "unresolved";
            d.why = "no observation occurs after " + model_.state_name(d.wrong) + " and up to " + model_.state_name(d.correct) +
                    " on this path that does not already occur at or before " + model_.state_name(d.wrong);
            note(d);
            break;
          }
          cap(d.candidates);
          const auto key = std::make_tuple(d.rule, d.wrong, d.correct, StateId{-1}, d.from);
          if (declined_.count(key)) break;
          d.kind = "aliasing";
          d.chosen = choose(d.candidates, d.from, d.target, !opt_.always_resolve, &d.keep_score);
          if (d.chosen < 0) {
            d.kind = "kept";
            declined_.insert(key);
            pending.push_back(d);
            break;
          }
          if (!insert(d)) break;
          changed = true;
        }
      }
    return changed;
  }

  // Step 4 (lines 10-14): a transition right after every branch of the path.
  bool branches(const Path& p) {
    bool changed = false;
    for (int i = 0; i + 1 < static_cast<int>(p.size()); ++i) {
      if (model_.task.children[z(p[z(i)])].size() < 2 || model_.task.is_terminal(p[z(i) + 1])) continue;
      const std::vector<int> ph = pl_.phases(nodes, p);
      if (ph[z(i) + 1] != ph[z(i)]) continue;  // already marked
      Pending d;
      d.branch = p[z(i)];
      d.correct = p[z(i) + 1];
      d.from = ph[z(i)];
      d.target = p[z(i) + 2];
      if (full()) {
        d.kind = "unresolved";
        d.why = "the limit of " + std::to_string(opt_.max_istates) + " internal state values (--max-istates) is reached";
        note(d);
        continue;
      }
      d.candidates = between(p, i, i + 1, d.from);
      if (d.candidates.empty()) {
        d.kind = "unresolved";
        d.why = "every observation of " + model_.state_name(d.correct) + " already occurs at or before the branch";
        note(d);
        continue;
      }
      cap(d.candidates);
      d.kind = "branch";
      d.chosen = choose(d.candidates, d.from, d.target, false, nullptr);
      if (insert(d)) changed = true;
    }
    return changed;
  }

  // Beyond Fig. 4.5 (--refine): with every transition in place, each one's observation is chosen again
  // among its candidates by P(success) of the whole controller, one pass in the order they were added.
  std::vector<Decision> refine() {
    std::vector<Decision> out;
    double current = eval_.evaluate(with_controller(model_, pl_.draft(nodes))).p_success;
    for (Pending& d : pending) {
      if ((d.kind != "aliasing" && d.kind != "branch") || d.candidates.size() < 2) continue;
      bool live = false;
      for (const Node& n : nodes) live = live || (n.origin == d.created && &n != &nodes[0]);
      if (!live) continue;
      Decision dec;
      dec.kind = "refine";
      dec.score = "P(success) of the whole controller";
      const ObsId was = d.candidates[z(d.chosen)].obs;
      int best = d.chosen;
      double best_score = current;
      std::vector<double> scores(d.candidates.size(), current);
      for (std::size_t i = 0; i < d.candidates.size(); ++i) {
        if (static_cast<int>(i) == d.chosen) continue;
        std::vector<Node> trial = nodes;
        for (std::size_t c = 1; c < trial.size(); ++c)
          if (trial[c].origin == d.created) trial[c].trigger = d.candidates[i].obs;
        if (!siblings_distinct(trial)) {
          scores[i] = -1;
          continue;
        }
        scores[i] = eval_.evaluate(with_controller(model_, pl_.draft(trial))).p_success;
        if (scores[i] > best_score && !same_score(scores[i], best_score)) {
          best = static_cast<int>(i);
          best_score = scores[i];
        }
      }
      for (std::size_t i = 0; i < d.candidates.size(); ++i)
        dec.candidates.push_back({model_.obs_name(d.candidates[i].obs), scores[i], std::nullopt, static_cast<int>(i) == best});
      if (best != d.chosen) {
        for (std::size_t c = 1; c < nodes.size(); ++c)
          if (nodes[c].origin == d.created) nodes[c].trigger = d.candidates[z(best)].obs;
        d.chosen = best;
        current = best_score;
      }
      dec.text = "Re-chose the transition on " + model_.obs_name(was) + " (added for " + model_.state_name(d.correct) + ") with every transition in place: " +
                 (model_.obs_name(d.candidates[z(d.chosen)].obs) == model_.obs_name(was) ? "kept it." : "now on " + model_.obs_name(d.candidates[z(d.chosen)].obs) + ".");
      out.push_back(dec);
    }
    return out;
  }

private:
  // No value has two transitions on the same observation.
  static bool siblings_distinct(const std::vector<Node>& nodes) {
    std::set<std::pair<int, ObsId>> seen;
    for (std::size_t c = 1; c < nodes.size(); ++c)
      if (!seen.insert({nodes[c].parent, nodes[c].trigger}).second) return false;
    return true;
  }

  // Adds the chosen transition unless the tree would then reach more than max_istates values.
  bool insert(Pending& d) {
    int created = -1;
    std::vector<Node> next = pl_.add_transition(nodes, d.from, d.candidates[z(d.chosen)].obs, &created);
    if (pl_.reached(next) > opt_.max_istates) {
      d.kind = "unresolved";
      d.why = "the limit of " + std::to_string(opt_.max_istates) + " internal state values (--max-istates) would be exceeded";
      note(d);
      return false;
    }
    nodes = std::move(next);
    d.created = created;
    pending.push_back(d);
    return true;
  }

  // An unresolved case is recorded once, however many passes meet it.
  void note(const Pending& d) {
    auto key = std::make_tuple(d.rule, d.wrong, d.correct, d.branch, d.from);
    if (noted_.insert(key).second) pending.push_back(d);
  }

  const Model& model_;
  const InternalStateOptions& opt_;
  Evaluator& eval_;
  const Planner& pl_;
  std::set<std::tuple<int, StateId, StateId, StateId, int>> noted_, declined_;
};

}  // namespace

SynthesisResult synthesize_dact_is_nocomm(const Model& model, const SynthOptions& options, Evaluator& evaluator) {
  const RunMeter meter(evaluator);
  SynthesisResult out;
  out.method = Method::DActISNoComm;
  const std::vector<ActRule> base = baseline_rules(model, options.baseline, &out.decisions);
  const TaskStructure st(model, options.noise_floor.value_or(0.0));
  Planner planner(model, st, base, task_paths(model, options.internal_state.max_paths));
  Method2 m2(model, options, evaluator, planner);

  int passes = 0;
  bool changed = true;
  while (changed && passes < options.internal_state.max_passes) {
    changed = false;
    ++passes;
    for (const Path& p : planner.paths()) {
      changed = m2.aliasing(p) || changed;
      changed = m2.branches(p) || changed;
    }
  }

  std::vector<Decision> refinements;
  if (options.internal_state.refine) refinements = m2.refine();
  const ControllerDraft draft = planner.draft(m2.nodes);
  out.model = with_controller(model, draft);
  const std::vector<std::string> name = planner.names(m2.nodes);
  const Model& shown = out.model;
  // The final IState rules that came from the transition a decision created (itself or its copies).
  auto rules_from = [&](int created) {
    std::vector<std::string> rules;
    for (std::size_t c = 1; c < m2.nodes.size(); ++c)
      if (m2.nodes[c].origin == created && !name[c].empty())
        for (const IStateRule& r : shown.controller->istate)
          if (shown.controller->istates.name(r.to) == name[c]) rules.push_back(rule_text(shown, r));
    return rules;
  };

  for (const Pending& d : m2.pending) {
    Decision dec;
    dec.kind = d.kind;
    if (d.rule >= 0) {
      const ActRule& r = planner.base()[z(d.rule)];
      dec.text = "Troublesome perceptual aliasing (Fig. 4.5, line 5): " + model.obs_name(r.on) + " -> " + model.action_name(r.action) +
                 " is correct in " + model.state_name(d.correct) + ", but " + model.obs_name(r.on) + " also occurs earlier on the path in " +
                 model.state_name(d.wrong) + ", where it is not, and robots would hold the same internal state value in both.";
    } else {
      dec.text = "Task branch at " + model.state_name(d.branch) + " (Fig. 4.5, line 10): a transition right after it, in " +
                 model.state_name(d.correct) + ", records which branch was taken.";
    }
    dec.score = "P(reach " + model.state_name(d.target) + "); P(success) shown second";
    if (d.kind == "unresolved") {
      dec.text += " Not resolved: " + d.why + ".";
      dec.score.clear();
    } else if (d.kind == "kept") {
      dec.text += " Left as it is: without a new transition P(reach " + model.state_name(d.target) + ") = " + num(d.keep_score) +
                  ", better than with any candidate (--always-resolve adds the best one anyway).";
      for (const RawCandidate& k : d.candidates)
        dec.candidates.push_back({model.obs_name(k.obs) + " (first in " + model.state_name(k.at) + ")", k.score, k.tiebreak, false});
    } else {
      const RawCandidate& c = d.candidates[z(d.chosen)];
      dec.rules = rules_from(d.created);
      dec.text += " Resolved with a transition on " + model.obs_name(c.obs) + ", which first occurs in " + model.state_name(c.at) +
                  " and never at or before " + model.state_name(d.kind == "branch" ? d.branch : d.wrong) + " on this path" +
                  (dec.rules.empty() ? "; a later transition superseded it (no path reaches it in the final controller)." : "; in the final controller:");
      for (std::size_t i = 0; i < d.candidates.size(); ++i) {
        const RawCandidate& k = d.candidates[i];
        dec.candidates.push_back({model.obs_name(k.obs) + " (first in " + model.state_name(k.at) + ")",
                                  k.score, k.tiebreak, static_cast<int>(i) == d.chosen});
      }
    }
    out.decisions.push_back(dec);
  }

  out.decisions.insert(out.decisions.end(), refinements.begin(), refinements.end());

  // Baseline pairs that are correct nowhere along the task (only below the noise floor) are dropped.
  for (const ActRule& r : base) {
    bool used = false;
    for (const DraftAct& a : draft.act) used = used || (a.on == r.on && a.action == r.action);
    if (!used) {
      Decision dec;
      dec.kind = "prune";
      Model tmp = model;
      tmp.controller = Controller{};
      dec.text = "The baseline rule is correct in no task state on a path once observations at or below the noise floor " +
                 num(options.noise_floor.value_or(0.0)) + " are ignored; it is left out.";
      dec.rules.push_back(rule_text(tmp, r));
      out.decisions.push_back(dec);
    }
  }
  if (planner.reached(m2.nodes) == 1) out.decisions.push_back({"note", "No troublesome aliasing and no branch needed internal state: the controller is the baseline.", {}, "", {}});
  if (changed) out.decisions.push_back({"note", "Stopped after " + std::to_string(passes) + " passes over the paths (--max-passes) with transitions still being added.", {}, "", {}});
  bool ambiguous = false;
  for (const Path& p : planner.paths()) planner.phases(m2.nodes, p, &ambiguous);
  if (ambiguous) out.decisions.push_back({"note", "Some internal state value has two transitions whose observations occur in the same task state: robots there can take either.", {}, "", {}});

  out.evaluation = evaluator.evaluate(out.model);
  out.evaluator = evaluator.describe();
  meter.stop(out, evaluator);
  return out;
}

}  // namespace mrsc::synth
