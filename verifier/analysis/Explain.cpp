// Failure attribution from expected visits v ((I - Q)^T v = e_start): a round from chain state i
// fails through (s_cur, rule) with some probability, so that share of P(failure) is sum_i v_i * it.
// Failure paths: a best-first search over prefixes of task moves, one block solve per prefix.
#include "mrsc/verifier/analysis/Explain.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"

#include <algorithm>
#include <map>
#include <queue>

namespace mrsc {
namespace {

// The rounds that keep the task in one task state u, over the non-trapped chain states of u: the
// block in which a trial with a given history of moves spends its time until the next move.
struct Block {
  std::vector<int> chain_of;       // local -> chain state
  std::map<int, int> local_of;     // chain state -> local
  solver::CsrMatrix<double> Q;
  std::vector<double> exit;
};

Block make_block(const AbsorbingChain<double>& chain, const TransientSystem<double>& sys, StateId u) {
  Block b;
  for (int i : sys.chain_of)
    if (chain.task_state[static_cast<std::size_t>(i)] == u) {
      b.local_of[i] = static_cast<int>(b.chain_of.size());
      b.chain_of.push_back(i);
    }
  b.Q.n = static_cast<int>(b.chain_of.size());
  b.Q.row_begin.push_back(0);
  for (int i : b.chain_of) {
    // exit: absorption, moves into trapped states, and every round that moves the task.
    double exit = chain.exit(i);
    for (auto k = chain.transitions.begin[static_cast<std::size_t>(i)]; k < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k) {
      int j = chain.transitions.index[static_cast<std::size_t>(k)];
      double p = chain.transitions.value[static_cast<std::size_t>(k)];
      auto it = b.local_of.find(j);
      if (it != b.local_of.end()) {
        b.Q.col.push_back(it->second);
        b.Q.val.push_back(p);
      } else {
        exit += p;  // j has another task state (a move), or is trapped in a closed class
      }
    }
    b.Q.row_begin.push_back(static_cast<std::int64_t>(b.Q.col.size()));
    b.exit.push_back(exit);
  }
  return b;
}

struct Prefix {
  std::vector<PathStep> steps;
  std::map<int, double> entrance;  // chain state -> probability of starting a round there with this history
  double mass = 0.0;
};

}  // namespace

Explanation explain(const Model& model, const ExplainOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller to explain");
  if (options.solver.kind == solver::SolverKind::Rational)
    throw InputError("--explain uses a double solver; drop --solver rational (the totals it explains are checked against analyze)");
  if (options.paths < 0) throw InputError("--paths must be at least 0");
  BuildOptions build = options.build;
  build.track_rules = true;
  AbsorbingChain<double> chain = build_chain<double>(model, build);
  ChainSolution<double> sol = solve_chain(chain, options.solver);
  const TransientSystem<double>& sys = sol.sys;
  Explanation out;
  out.states = chain.size();
  if (sol.start >= 0) {
    out.p_failure = sol.forward[1][static_cast<std::size_t>(sol.start)];
    out.p_stuck = sol.forward[2][static_cast<std::size_t>(sol.start)];
  } else {
    out.p_stuck = 1.0;
  }

  // Failure by (task state, rule) and by task state. The robot observed in the round's task state
  // (the chain state's); the action may have been applied later in the round, elsewhere.
  auto shared_states = [&](ObsId x, StateId observed_in) {
    std::vector<StateId> out_states;
    for (StateId s = 0; s < model.state_count(); ++s)
      if (s != observed_in && !model.task.is_terminal(s) && model.world.O.probability(s, x) > 0) out_states.push_back(s);
    return out_states;
  };
  std::map<std::pair<StateId, int>, FailureShare> by_rule;
  std::map<StateId, double> by_state;
  for (int b = 0; b < sys.size(); ++b) {
    int i = sys.chain_of[static_cast<std::size_t>(b)];
    double v = sol.visits[static_cast<std::size_t>(b)];
    StateId observed_in = chain.task_state[static_cast<std::size_t>(i)];
    for (auto k = chain.failure_begin[static_cast<std::size_t>(i)]; k < chain.failure_begin[static_cast<std::size_t>(i) + 1]; ++k) {
      const auto& f = chain.failure_sources[static_cast<std::size_t>(k)];
      FailureShare& share = by_rule[{f.at, f.act}];
      share.at = f.at;
      share.rule = f.act;
      double p = v * f.p;
      share.p += p;
      by_state[f.at] += p;
      if (f.segment != 0) share.p_after_move += p;
      auto others = shared_states(model.controller->act[static_cast<std::size_t>(f.act)].on, observed_in);
      if (!others.empty()) {
        share.p_shared += p;
        for (StateId s : others)
          if (std::find(share.shared_with.begin(), share.shared_with.end(), s) == share.shared_with.end()) share.shared_with.push_back(s);
      }
    }
  }
  for (auto& [key, share] : by_rule) {
    std::sort(share.shared_with.begin(), share.shared_with.end());
    out.failures.push_back(share);
  }
  std::stable_sort(out.failures.begin(), out.failures.end(), [](const auto& a, const auto& b) { return a.p > b.p; });
  for (const auto& [s, p] : by_state) out.failure_by_state.emplace_back(s, p);

  // Stuck by the task state of the closed class entered (the task state is constant in a closed
  // class: it can only move forward along the DAG, and a move would leave the class).
  std::vector<int> class_of(static_cast<std::size_t>(chain.size()), -1);
  for (std::size_t c = 0; c < sys.closed_classes.size(); ++c)
    for (int i : sys.closed_classes[c]) class_of[static_cast<std::size_t>(i)] = static_cast<int>(c);
  std::vector<double> into_class(sys.closed_classes.size(), 0.0);
  if (sol.start < 0) into_class[static_cast<std::size_t>(class_of[static_cast<std::size_t>(chain.initial)])] = 1.0;
  for (int b = 0; b < sys.size(); ++b) {
    int i = sys.chain_of[static_cast<std::size_t>(b)];
    for (auto k = chain.transitions.begin[static_cast<std::size_t>(i)]; k < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k) {
      int c = class_of[static_cast<std::size_t>(chain.transitions.index[static_cast<std::size_t>(k)])];
      if (c >= 0) into_class[static_cast<std::size_t>(c)] += sol.visits[static_cast<std::size_t>(b)] * chain.transitions.value[static_cast<std::size_t>(k)];
    }
  }
  std::map<StateId, StuckShare> stuck;
  for (std::size_t c = 0; c < sys.closed_classes.size(); ++c) {
    StateId u = chain.task_state[static_cast<std::size_t>(sys.closed_classes[c][0])];
    StuckShare& s = stuck[u];
    s.state = u;
    s.p += into_class[c];
    s.chain_states += static_cast<int>(sys.closed_classes[c].size());
  }
  for (const auto& [u, s] : stuck) out.stuck.push_back(s);
  out.edge_flows = edge_flows(model, chain, sol);

  if (options.paths == 0) return out;

  // Failure paths. A prefix is a history of moves; its entrance distribution says where rounds
  // start right after its last move. Expected visits within the block of its task state give the
  // failures that end it here and the moves that extend it. Complete paths from different prefixes
  // (a move made mid-round or in a later round) add up.
  std::map<StateId, Block> blocks;
  auto cmp = [](const std::shared_ptr<Prefix>& a, const std::shared_ptr<Prefix>& b) { return a->mass < b->mass; };
  std::priority_queue<std::shared_ptr<Prefix>, std::vector<std::shared_ptr<Prefix>>, decltype(cmp)> queue(cmp);
  std::map<std::vector<PathStep>, std::shared_ptr<Prefix>> pending;
  struct PathKey {
    std::vector<PathStep> steps;
    StateId at;
    int rule;
    bool operator<(const PathKey& o) const {
      if (at != o.at) return at < o.at;
      if (rule != o.rule) return rule < o.rule;
      if (steps.size() != o.steps.size()) return steps.size() < o.steps.size();
      for (std::size_t k = 0; k < steps.size(); ++k) {
        if (steps[k].act != o.steps[k].act) return steps[k].act < o.steps[k].act;
        if (steps[k].entered != o.steps[k].entered) return steps[k].entered < o.steps[k].entered;
      }
      return false;
    }
  };
  std::map<PathKey, double> complete;
  if (sol.start >= 0) {
    auto root = std::make_shared<Prefix>();
    root->entrance[chain.initial] = 1.0;
    root->mass = 1.0;
    pending[root->steps] = root;
    queue.push(root);
  }
  int explored = 0;
  while (!queue.empty()) {
    std::shared_ptr<Prefix> p = queue.top();
    queue.pop();
    if (pending.erase(p->steps) == 0) continue;  // already merged and processed
    if (explored >= options.max_prefixes) {
      out.paths_complete = false;
      out.unexplored += p->mass;
      continue;
    }
    ++explored;
    StateId u = p->steps.empty() ? model.task.start : p->steps.back().entered;
    auto bit = blocks.find(u);
    if (bit == blocks.end()) bit = blocks.emplace(u, make_block(chain, sys, u)).first;
    const Block& block = bit->second;
    std::vector<double> e(static_cast<std::size_t>(block.Q.n), 0.0);
    bool any = false;
    for (const auto& [i, m] : p->entrance) {
      auto it = block.local_of.find(i);
      if (it == block.local_of.end()) continue;  // a trapped state: stuck, not a failure path
      e[static_cast<std::size_t>(it->second)] += m;
      any = true;
    }
    if (!any) continue;
    std::vector<double> w = solve_visits(block.Q, block.exit, e, options.solver);
    for (int l = 0; l < block.Q.n; ++l) {
      double v = w[static_cast<std::size_t>(l)];
      if (v == 0.0) continue;
      int i = block.chain_of[static_cast<std::size_t>(l)];
      for (auto k = chain.failure_begin[static_cast<std::size_t>(i)]; k < chain.failure_begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto& f = chain.failure_sources[static_cast<std::size_t>(k)];
        PathKey key{p->steps, f.at, f.act};
        const auto& seg = chain.segments[static_cast<std::size_t>(f.segment)];
        key.steps.insert(key.steps.end(), seg.begin(), seg.end());
        complete[key] += v * f.p;
      }
      for (auto k = chain.move_begin[static_cast<std::size_t>(i)]; k < chain.move_begin[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto& mv = chain.moves[static_cast<std::size_t>(k)];
        std::vector<PathStep> steps = p->steps;
        const auto& seg = chain.segments[static_cast<std::size_t>(mv.segment)];
        steps.insert(steps.end(), seg.begin(), seg.end());
        auto [it, inserted] = pending.try_emplace(steps, nullptr);
        if (inserted) {
          it->second = std::make_shared<Prefix>();
          it->second->steps = steps;
        }
        it->second->entrance[mv.to] += v * mv.p;
        it->second->mass += v * mv.p;
        if (inserted) queue.push(it->second);
      }
    }
    // Prefixes whose mass grew after being queued are re-queued with their new priority.
    std::vector<std::shared_ptr<Prefix>> requeue;
    for (const auto& [steps, q] : pending) requeue.push_back(q);
    while (!queue.empty()) queue.pop();
    for (auto& q : requeue) queue.push(q);
  }
  for (const auto& [key, prob] : complete) out.paths.push_back(FailurePath{key.steps, key.at, key.rule, prob});
  std::stable_sort(out.paths.begin(), out.paths.end(), [](const auto& a, const auto& b) { return a.p > b.p; });
  if (static_cast<int>(out.paths.size()) > options.paths) out.paths.resize(static_cast<std::size_t>(options.paths));
  return out;
}

}  // namespace mrsc
