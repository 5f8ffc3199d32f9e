// The folded round of the Monte Carlo engine (the per-robot part of Fig. 4.2's round): the
// distribution of (message sent, new internal state, action or "wait for Cr") per (s, m).
#include "mrsc/montecarlo/RoundFold.hpp"

#include <map>
#include <tuple>

namespace mrsc::mc {
namespace {

// Beyond these the tables cost more memory than the draws they save: the unfolded loop runs.
constexpr double kMaxStateTables = 1e6;      // (task state, internal state) pairs
constexpr std::size_t kMaxOutcomes = 1 << 24;  // folded outcomes in all

// Step 4 on (x, m) needs Cr when a rule that needs a message can be tried before a rule that
// needs none fires for certain.
bool needs_messages(const CompiledModel& c, std::int32_t x, std::int32_t m) {
  for (std::uint32_t i = c.act_begin[static_cast<std::size_t>(x)]; i < c.act_begin[static_cast<std::size_t>(x) + 1]; ++i) {
    const auto& r = c.act[i];
    if (r.in != kAnyIState && r.in != m) continue;
    if (r.needs != 0) return true;
    if (r.p >= 1.0) return false;
  }
  return false;
}

// Step 4 on (x, m) with the messages `cr`, by fall-through in file order: (action or kIdle, p).
template <class Add>
void act_distribution(const CompiledModel& c, std::int32_t x, std::int32_t m, std::uint64_t cr, Add add) {
  double idle = 1.0;
  for (std::uint32_t i = c.act_begin[static_cast<std::size_t>(x)]; i < c.act_begin[static_cast<std::size_t>(x) + 1]; ++i) {
    const auto& r = c.act[i];
    if ((r.in != kAnyIState && r.in != m) || (r.needs & ~cr) != 0) continue;
    add(r.action, idle * r.p);
    if (r.p >= 1.0) return;
    idle *= 1.0 - r.p;
  }
  add(CompiledModel::kIdle, idle);
}

}  // namespace

void build_act_table(const CompiledModel& c, std::size_t k, std::uint64_t cr, std::vector<AliasCell>& out) {
  std::vector<double> weights;
  std::vector<std::int32_t> values;
  act_distribution(c, c.deferred[k].x, c.deferred[k].m, cr, [&](std::int32_t a, double p) {
    if (p <= 0.0) return;
    for (std::size_t i = 0; i < values.size(); ++i)
      if (values[i] == a) {
        weights[i] += p;
        return;
      }
    values.push_back(a);
    weights.push_back(p);
  });
  build_alias(weights, values, out);
}

void fold_rounds(CompiledModel& c, const std::vector<std::vector<std::pair<std::int32_t, double>>>& observed) {
  const auto M = static_cast<std::size_t>(c.istate_count);
  if (c.roles_matter || static_cast<double>(c.state_count) * static_cast<double>(M) > kMaxStateTables) return;

  // Step 3 per observation: the first Comm rule that fires, as (bit, p); nothing when no Act rule
  // reads a message (the draw could not change anything).
  const auto X = static_cast<std::size_t>(c.observation_count);
  std::vector<std::vector<std::pair<std::uint64_t, double>>> sends(X);
  for (std::size_t x = 0; x < X; ++x) {
    double silent = 1.0;
    if (c.messages_matter)
      for (std::uint32_t i = c.comm_begin[x]; i < c.comm_begin[x + 1] && silent > 0.0; ++i) {
        sends[x].emplace_back(c.comm[i].bit, silent * c.comm[i].p);
        silent = c.comm[i].p >= 1.0 ? 0.0 : silent * (1.0 - c.comm[i].p);
      }
    if (silent > 0.0) sends[x].emplace_back(0, silent);
  }
  // Context numbers of the (x, m') whose step 4 waits for Cr, in the order first met.
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> context;

  c.round_begin.assign(static_cast<std::size_t>(c.state_count) * M + 1, 0);
  std::vector<CompiledModel::RoundOutcome> values;
  std::vector<double> weights;
  std::map<std::tuple<std::uint64_t, std::int32_t, std::int32_t>, std::size_t> where;
  auto add = [&](const CompiledModel::RoundOutcome& o, double w) {
    if (w <= 0.0) return;
    auto [it, fresh] = where.try_emplace({o.bit, o.next, o.act}, values.size());
    if (fresh) {
      values.push_back(o);
      weights.push_back(w);
    } else {
      weights[it->second] += w;
    }
  };
  for (StateId s = 0; s < c.state_count; ++s) {
    for (std::size_t m = 0; m < M; ++m) {
      c.round_begin[static_cast<std::size_t>(s) * M + m] = static_cast<std::uint32_t>(c.round_alias.size());
      if (c.terminal[static_cast<std::size_t>(s)]) continue;
      values.clear();
      weights.clear();
      where.clear();
      const auto mm = static_cast<std::int32_t>(m);
      for (const auto& [x, px] : observed[static_cast<std::size_t>(s)]) {
        if (x == kNoObservation) {  // ⊥ matches no rule
          add({0, mm, CompiledModel::kIdle}, px);
          continue;
        }
        // Step 2, ordered with fall-through on the rules filed under x, on the m before the update.
        double go_on = 1.0;
        std::vector<std::pair<std::int32_t, double>> next;
        for (std::uint32_t i = c.istate_begin[static_cast<std::size_t>(x)]; i < c.istate_begin[static_cast<std::size_t>(x) + 1]; ++i) {
          const auto& r = c.istate[i];
          if (r.in != kAnyIState && r.in != mm) continue;
          next.emplace_back(r.to, go_on * r.p);
          if (r.p >= 1.0) {
            go_on = 0.0;
            break;
          }
          go_on *= 1.0 - r.p;
        }
        next.emplace_back(mm, go_on);
        for (const auto& [m2, pm] : next) {
          if (pm <= 0.0) continue;
          const bool wait = c.messages_matter && needs_messages(c, x, m2);
          std::int32_t k = 0;
          if (wait) k = context.try_emplace({x, m2}, static_cast<std::int32_t>(context.size())).first->second;
          for (const auto& [bit, pb] : sends[static_cast<std::size_t>(x)]) {
            if (wait) {
              add({bit, m2, CompiledModel::kDeferred - k}, px * pm * pb);
              continue;
            }
            // Step 4 on the updated internal state; no rule that could fire reads Cr.
            act_distribution(c, x, m2, 0, [&](std::int32_t a, double pa) { add({bit, m2, a}, px * pm * pb * pa); });
          }
        }
      }
      if (c.round_outcomes.size() + values.size() > kMaxOutcomes) {  // too large: stay unfolded
        c.round_alias.clear();
        c.round_begin.clear();
        c.round_outcomes.clear();
        return;
      }
      std::vector<std::int32_t> index(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) index[i] = static_cast<std::int32_t>(c.round_outcomes.size() + i);
      c.round_outcomes.insert(c.round_outcomes.end(), values.begin(), values.end());
      build_alias(weights, index, c.round_alias);
    }
  }
  c.round_begin.back() = static_cast<std::uint32_t>(c.round_alias.size());
  c.deferred.resize(context.size());
  for (const auto& [xm, k] : context) c.deferred[static_cast<std::size_t>(k)] = {xm.first, xm.second};
  c.folded = true;
}

}  // namespace mrsc::mc
