// Exact curves by forward iteration of the distribution over chain states: the task's chain gives
// P(reached by round t) from each round's entries; the allocation chain gives the shares' moments.
#include "mrsc/verifier/analysis/Curves.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/world/FreeRunning.hpp"

#include <chrono>
#include <cmath>

namespace mrsc {
namespace {

// One round of pi' = pi Q; returns the mass that left through success and failure.
void step(const AbsorbingChain<double>& c, const std::vector<double>& pi, std::vector<double>& next, double* success, double* failure) {
  std::fill(next.begin(), next.end(), 0.0);
  for (int i = 0; i < c.size(); ++i) {
    const double p = pi[static_cast<std::size_t>(i)];
    if (p == 0.0) continue;
    *success += p * c.to_success[static_cast<std::size_t>(i)];
    *failure += p * c.to_failure[static_cast<std::size_t>(i)];
    for (std::int64_t e = c.transitions.begin[static_cast<std::size_t>(i)]; e < c.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e)
      next[static_cast<std::size_t>(c.transitions.index[static_cast<std::size_t>(e)])] += p * c.transitions.value[static_cast<std::size_t>(e)];
  }
}

}  // namespace

Curves exact_curves(const Model& model, long rounds, const BuildOptions& options) {
  if (rounds < 0) throw InputError("the number of rounds of the curves must be at least 0");
  const auto t0 = std::chrono::steady_clock::now();
  Curves out;
  out.rounds = rounds;
  const auto T = static_cast<std::size_t>(rounds);

  // The task: P(u reached by round t) = [u = start] + sum over rounds k <= t of P(enter u in round k).
  {
    const AbsorbingChain<double> c = build_chain<double>(model, options);
    out.task_chain_states = c.size();
    out.transitions += c.transition_count();
    const auto S = static_cast<std::size_t>(model.state_count());
    out.reached.assign(S, std::vector<double>(T + 1, 0.0));
    out.reached[static_cast<std::size_t>(model.task.start)][0] = 1.0;
    out.success.assign(T + 1, 0.0);
    out.failure.assign(T + 1, 0.0);
    std::vector<double> pi(static_cast<std::size_t>(c.size()), 0.0), next(pi.size());
    pi[static_cast<std::size_t>(c.initial)] = 1.0;
    std::vector<double> entered(S);
    double success = 0.0, failure = 0.0;
    for (std::size_t t = 1; t <= T; ++t) {
      std::fill(entered.begin(), entered.end(), 0.0);
      for (int i = 0; i < c.size(); ++i) {
        const double p = pi[static_cast<std::size_t>(i)];
        if (p == 0.0) continue;
        for (std::int64_t e = c.entries.begin[static_cast<std::size_t>(i)]; e < c.entries.begin[static_cast<std::size_t>(i) + 1]; ++e)
          entered[static_cast<std::size_t>(c.entries.index[static_cast<std::size_t>(e)])] += p * c.entries.value[static_cast<std::size_t>(e)];
      }
      step(c, pi, next, &success, &failure);
      pi.swap(next);
      for (std::size_t u = 0; u < S; ++u) out.reached[u][t] = out.reached[u][t - 1] + entered[u];
      out.success[t] = success;
      out.failure[t] = failure;
    }
  }

  // The allocation: the same robots, with the task's verdict taken away.
  {
    const auto world = make_world(model);
    const FreeRunning free(*world);
    BuildOptions o = options;
    o.world = &free;
    o.track_rules = false;
    const AbsorbingChain<double> c = build_chain<double>(model, o);
    out.allocation_chain_states = c.size();
    out.transitions += c.transition_count();
    const auto R = static_cast<std::size_t>(world->role_count());
    for (std::size_t r = 0; r < R; ++r) out.roles.push_back(world->role_name(static_cast<RoleId>(r)));
    out.share_mean.assign(R, std::vector<double>(T + 1, 0.0));
    out.share_sd = out.share_mean;
    // The share of each role in each chain state.
    std::vector<double> share(static_cast<std::size_t>(c.size()) * R, 0.0);
    const double N = model.robots;
    for (int i = 0; i < c.size(); ++i) {
      const std::uint32_t* n = c.counts_of(i);
      for (int k = 0; k < c.classes(); ++k) share[static_cast<std::size_t>(i) * R + static_cast<std::size_t>(k / c.istates)] += n[k] / N;
    }
    std::vector<double> pi(static_cast<std::size_t>(c.size()), 0.0), next(pi.size());
    pi[static_cast<std::size_t>(c.initial)] = 1.0;
    double ignored_s = 0.0, ignored_f = 0.0;
    for (std::size_t t = 0;; ++t) {
      for (std::size_t r = 0; r < R; ++r) {
        double m1 = 0.0, m2 = 0.0;
        for (std::size_t i = 0; i < pi.size(); ++i) {
          const double x = share[i * R + r];
          m1 += pi[i] * x;
          m2 += pi[i] * x * x;
        }
        out.share_mean[r][t] = m1;
        out.share_sd[r][t] = std::sqrt(std::max(0.0, m2 - m1 * m1));
      }
      if (t == T) break;
      step(c, pi, next, &ignored_s, &ignored_f);
      pi.swap(next);
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mrsc
