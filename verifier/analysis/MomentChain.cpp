// Expands every round of a tracked chain into the tree of task states it enters (docs/semantics.md,
// step 5: actions are applied one at a time), so that properties can look at every moment.
#include "mrsc/verifier/analysis/MomentChain.hpp"

#include "mrsc/model/Errors.hpp"

#include <cmath>
#include <deque>
#include <map>
#include <tuple>

namespace mrsc {
namespace {

template <class Scalar>
struct Course {  // one way a round can go: the non-terminal task states it enters, then how it ends
  std::vector<StateId> entered;
  typename MomentChain<Scalar>::Kind end;  // RoundStart: goes on to chain state `to`
  int to = -1;                             // RoundStart: the chain state; Success/Failure: the task state
  Scalar p;
  std::uint32_t sent = 0;                  // the tracked messages this round sent
};

void require_equal(double a, double b, const std::string& what) {
  if (!(std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b)))) {
    throw AnalysisError("internal consistency check failed: " + what + " (" + std::to_string(a) + " vs " + std::to_string(b) +
                        "); please report this");
  }
}
void require_equal(const mpq_class& a, const mpq_class& b, const std::string& what) {
  if (a != b) throw AnalysisError("internal consistency check failed: " + what + " (" + a.get_str() + " vs " + b.get_str() + "); please report this");
}

std::vector<StateId> entered_states(const std::vector<PathStep>& steps) {
  std::vector<StateId> out;
  out.reserve(steps.size());
  for (const auto& s : steps) out.push_back(s.entered);
  return out;
}

// The courses of the round from chain state i, read off the tracked chain. A round that ends in a
// chain state of the same task state moved nothing (the task never returns to a state it left).
template <class Scalar>
std::vector<Course<Scalar>> courses(const AbsorbingChain<Scalar>& chain, int i) {
  using Kind = typename MomentChain<Scalar>::Kind;
  const auto u = static_cast<std::size_t>(i);
  const StateId s = chain.task_state[u];
  std::vector<Course<Scalar>> out;
  std::map<int, Scalar> moved;  // per target: the tracked moves, to check against Q
  // A round that goes on to chain state j sent what j records (AbsorbingChain::sent).
  auto sent_into = [&](int j) { return chain.sent.empty() ? 0u : chain.sent[static_cast<std::size_t>(j)]; };
  for (std::int64_t k = chain.transitions.begin[u]; k < chain.transitions.begin[u + 1]; ++k) {
    const int j = chain.transitions.index[static_cast<std::size_t>(k)];
    if (chain.task_state[static_cast<std::size_t>(j)] == s)
      out.push_back({{}, Kind::RoundStart, j, chain.transitions.value[static_cast<std::size_t>(k)], sent_into(j)});
    else moved[j] = Scalar(0);
  }
  for (std::int64_t k = chain.move_begin[u]; k < chain.move_begin[u + 1]; ++k) {
    const auto& m = chain.moves[static_cast<std::size_t>(k)];
    if (chain.task_state[static_cast<std::size_t>(m.to)] == s)
      throw AnalysisError("internal consistency check failed: a round that moved the task ended in its own task state; please report this");
    out.push_back({entered_states(chain.segments[static_cast<std::size_t>(m.segment)]), Kind::RoundStart, m.to, m.p, sent_into(m.to)});
    moved[m.to] += m.p;
  }
  for (std::int64_t k = chain.transitions.begin[u]; k < chain.transitions.begin[u + 1]; ++k) {
    const int j = chain.transitions.index[static_cast<std::size_t>(k)];
    if (chain.task_state[static_cast<std::size_t>(j)] != s)
      require_equal(moved[j], chain.transitions.value[static_cast<std::size_t>(k)], "the tracked moves of a round add up to its transition");
  }
  Scalar success(0), failure(0);
  for (std::int64_t k = chain.success_begin[u]; k < chain.success_begin[u + 1]; ++k) {
    const auto& e = chain.successes[static_cast<std::size_t>(k)];
    std::vector<StateId> seq = entered_states(chain.segments[static_cast<std::size_t>(e.segment)]);
    seq.pop_back();  // the terminal state: the trial ends there
    out.push_back({std::move(seq), Kind::Success, e.state, e.p, e.sent});
    success += e.p;
  }
  for (std::int64_t k = chain.failure_begin[u]; k < chain.failure_begin[u + 1]; ++k) {
    const auto& f = chain.failure_sources[static_cast<std::size_t>(k)];
    out.push_back({entered_states(chain.segments[static_cast<std::size_t>(f.segment)]), Kind::Failure, f.at, f.p, f.sent});
    failure += f.p;
  }
  require_equal(success, chain.to_success[u], "the tracked successes of a round add up to its success probability");
  require_equal(failure, chain.to_failure[u], "the tracked failures of a round add up to its failure probability");
  return out;
}

}  // namespace

template <class Scalar>
MomentChain<Scalar> build_moment_chain(const AbsorbingChain<Scalar>& chain) {
  using Kind = typename MomentChain<Scalar>::Kind;
  if (chain.segments.empty()) throw AnalysisError("internal error: the moment chain needs a chain built with tracked moves; please report this");
  const int n = chain.size();
  const std::size_t M = static_cast<std::size_t>(chain.classes());  // counts per (role, internal state)
  MomentChain<Scalar> mc;
  mc.round_starts = n;
  mc.initial = chain.initial;
  const bool tracks_sent = !chain.sent.empty();
  auto add_node = [&](Kind k, StateId t, int round, int depth, std::uint32_t sent) {
    mc.kind.push_back(k);
    mc.task.push_back(t);
    mc.round.push_back(round);
    mc.depth.push_back(depth);
    if (tracks_sent) mc.sent.push_back(sent), mc.coarse.push_back(mc.size() - 1);
    return mc.size() - 1;
  };
  for (int i = 0; i < n; ++i)
    add_node(Kind::RoundStart, chain.task_state[static_cast<std::size_t>(i)], i, 0, tracks_sent ? chain.sent[static_cast<std::size_t>(i)] : 0u);

  // Ended moments, one per (how, where, the round's robot counts, the messages it sent).
  std::map<std::tuple<int, StateId, std::vector<std::uint32_t>, std::uint32_t>, int> ended;
  auto end_node = [&](Kind k, StateId t, int i, std::uint32_t sent) {
    std::vector<std::uint32_t> counts(chain.counts_of(i), chain.counts_of(i) + M);
    auto [it, fresh] = ended.try_emplace({static_cast<int>(k), t, std::move(counts), sent}, -1);
    if (fresh) it->second = add_node(k, t, i, 0, sent);
    return it->second;
  };

  std::vector<std::map<int, Scalar>> rows(static_cast<std::size_t>(n));
  std::vector<Scalar> mass;  // per node of the current round's tree (indexed from the first new node)
  for (int i = 0; i < n; ++i) {
    const int first_new = mc.size();
    // (node, task state entered, messages the round sent) -> node, this round only: the round's
    // messages are sent before any action is applied (step 3), so its moments carry them.
    std::map<std::tuple<int, StateId, std::uint32_t>, int> child;
    std::map<std::pair<int, StateId>, int> coarse_child;  // the same without the messages: -> coarse node
    std::vector<Course<Scalar>> cs = courses(chain, i);
    // Pass 1: the tree of every course's entered sequence, and each tree node's probability.
    std::vector<int> leaf(cs.size());
    mass.clear();
    for (std::size_t c = 0; c < cs.size(); ++c) {
      int at = i, at_coarse = i;
      for (std::size_t d = 0; d < cs[c].entered.size(); ++d) {
        auto [it, fresh] = child.try_emplace({at, cs[c].entered[d], cs[c].sent}, -1);
        if (fresh) {
          it->second = add_node(Kind::MidRound, cs[c].entered[d], i, static_cast<int>(d) + 1, cs[c].sent);
          mass.push_back(Scalar(0));
          mc.max_depth = std::max(mc.max_depth, static_cast<int>(d) + 1);
        }
        if (tracks_sent) {
          auto [ct, first] = coarse_child.try_emplace({at_coarse, cs[c].entered[d]}, it->second);
          at_coarse = ct->second;
          mc.coarse[static_cast<std::size_t>(it->second)] = at_coarse;
        }
        at = it->second;
        mass[static_cast<std::size_t>(at - first_new)] += cs[c].p;
      }
      leaf[c] = at;
    }
    rows.resize(static_cast<std::size_t>(mc.size()));
    // Pass 2: edges. The round start's are the chain's own numbers (its row sums to 1); a deeper
    // node's are conditional on reaching it: the probability through the child over its own.
    auto scale = [&](int node) -> Scalar { return node == i ? Scalar(1) : mass[static_cast<std::size_t>(node - first_new)]; };
    for (const auto& [key, node] : child)
      rows[static_cast<std::size_t>(std::get<0>(key))][node] += mass[static_cast<std::size_t>(node - first_new)] / scale(std::get<0>(key));
    for (std::size_t c = 0; c < cs.size(); ++c) {
      int target = cs[c].end == Kind::RoundStart ? cs[c].to : end_node(cs[c].end, cs[c].to, i, cs[c].sent);
      rows.resize(static_cast<std::size_t>(mc.size()));
      rows[static_cast<std::size_t>(leaf[c])][target] += cs[c].p / scale(leaf[c]);
    }
  }
  rows.resize(static_cast<std::size_t>(mc.size()));
  // The trial's first moment gets a node of its own when a later round can start in the initial chain
  // state again, so that `init` holds at the first moment only (its edges are the same).
  bool reentered = false;
  for (const auto& row : rows) reentered = reentered || row.count(chain.initial) > 0;
  if (reentered) {
    mc.initial = add_node(Kind::RoundStart, chain.task_state[static_cast<std::size_t>(chain.initial)], chain.initial, 0, 0u);
    rows.push_back(rows[static_cast<std::size_t>(chain.initial)]);
  }
  for (const auto& row : rows) {
    for (const auto& [j, p] : row) {
      if (!is_positive(p)) continue;
      mc.next.index.push_back(j);
      mc.next.value.push_back(p);
    }
    mc.next.begin.push_back(static_cast<std::int64_t>(mc.next.index.size()));
  }
  return mc;
}

template <class Scalar>
std::vector<char> moment_stuck(const MomentChain<Scalar>& mc) {
  const int n = mc.size();
  std::vector<std::vector<int>> pred(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (std::int64_t k = mc.next.begin[static_cast<std::size_t>(i)]; k < mc.next.begin[static_cast<std::size_t>(i) + 1]; ++k)
      pred[static_cast<std::size_t>(mc.next.index[static_cast<std::size_t>(k)])].push_back(i);
  std::vector<char> can_end(static_cast<std::size_t>(n), 0);
  std::deque<int> work;
  for (int i = 0; i < n; ++i)
    if (mc.ended(i)) can_end[static_cast<std::size_t>(i)] = 1, work.push_back(i);
  while (!work.empty()) {
    int j = work.front();
    work.pop_front();
    for (int i : pred[static_cast<std::size_t>(j)])
      if (!can_end[static_cast<std::size_t>(i)]) can_end[static_cast<std::size_t>(i)] = 1, work.push_back(i);
  }
  // With sent labels a mid-round moment knows what its round sent; `stuck` does not look at that
  // (docs/exact-analysis.md): a moment can end when some moment of its coarse class can.
  if (!mc.coarse.empty()) {
    std::vector<char> class_can_end(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i)
      if (can_end[static_cast<std::size_t>(i)]) class_can_end[static_cast<std::size_t>(mc.coarse[static_cast<std::size_t>(i)])] = 1;
    for (int i = 0; i < n; ++i) can_end[static_cast<std::size_t>(i)] = class_can_end[static_cast<std::size_t>(mc.coarse[static_cast<std::size_t>(i)])];
  }
  std::vector<char> stuck(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) stuck[static_cast<std::size_t>(i)] = !can_end[static_cast<std::size_t>(i)];
  return stuck;
}

template struct MomentChain<double>;
template struct MomentChain<mpq_class>;
template MomentChain<double> build_moment_chain<double>(const AbsorbingChain<double>&);
template MomentChain<mpq_class> build_moment_chain<mpq_class>(const AbsorbingChain<mpq_class>&);
template std::vector<char> moment_stuck<double>(const MomentChain<double>&);
template std::vector<char> moment_stuck<mpq_class>(const MomentChain<mpq_class>&);

}  // namespace mrsc
