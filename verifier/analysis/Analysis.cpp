// The exact analysis as a narrated pipeline: build the chain -> find the closed classes -> take the
// transient block -> solve (I - Q) h = b forward and (I - Q)^T v = e_start -> read off the answers.
#include "mrsc/verifier/analysis/Analysis.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"

#include <cfenv>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace mrsc {
namespace {

using solver::Columns;

Number number(double x) { return Number{x, std::nullopt}; }
Number number(const mpq_class& x) { return Number{x.get_d(), x}; }

// Absolute agreement expected between two ways of computing one double quantity.
constexpr double kConsistency = 1e-9;

void require_close(double a, double b, const std::string& what) {
  if (!(std::fabs(a - b) <= kConsistency)) {
    std::ostringstream o;
    o.precision(17);
    o << "internal consistency check failed: " << what << " (" << a << " vs " << b << "); please report this";
    throw AnalysisError(o.str());
  }
}
void require_close(const mpq_class& a, const mpq_class& b, const std::string& what) {
  if (a != b)
    throw AnalysisError("internal consistency check failed: " + what + " (" + a.get_str() + " vs " + b.get_str() + "); please report this");
}

// P(success/failure within K rounds) by transient iteration of the distribution over chain states,
// in doubles for every solver (exact fractions of K-step probabilities grow without bound).
template <class Scalar>
AnalysisResult::Horizon horizon(const AbsorbingChain<Scalar>& chain, long K) {
  const int n = chain.size();
  std::vector<double> pi(static_cast<std::size_t>(n), 0.0), next(static_cast<std::size_t>(n));
  pi[static_cast<std::size_t>(chain.initial)] = 1.0;
  double succ = 0.0, fail = 0.0;
  std::vector<double> q(chain.transitions.value.size());
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = to_double(chain.transitions.value[k]);
  std::vector<double> ts(static_cast<std::size_t>(n)), tf(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ts[static_cast<std::size_t>(i)] = to_double(chain.to_success[static_cast<std::size_t>(i)]);
    tf[static_cast<std::size_t>(i)] = to_double(chain.to_failure[static_cast<std::size_t>(i)]);
  }
  long round = 0;
  double running = 1.0;
  for (; round < K; ++round) {
    if (running <= 1e-16) break;  // later rounds add at most `running` (reported as the bound)
    std::fill(next.begin(), next.end(), 0.0);
    for (int i = 0; i < n; ++i) {
      double p = pi[static_cast<std::size_t>(i)];
      if (p == 0.0) continue;
      succ += p * ts[static_cast<std::size_t>(i)];
      fail += p * tf[static_cast<std::size_t>(i)];
      for (std::int64_t e = chain.transitions.begin[static_cast<std::size_t>(i)]; e < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e)
        next[static_cast<std::size_t>(chain.transitions.index[static_cast<std::size_t>(e)])] += p * q[static_cast<std::size_t>(e)];
    }
    std::swap(pi, next);
    running = 0.0;
    for (double p : pi) running += p;
  }
  AnalysisResult::Horizon h;
  h.rounds = K;
  h.iterated = round;
  h.bound = round < K ? running : 0.0;
  h.p_success = number(succ);
  h.p_failure = number(fail);
  return h;
}

template <class Scalar>
AnalysisResult run(const Model& model, const AnalysisOptions& options) {
  AnalysisResult out;
  out.robots = model.robots;

  // 1. Compile task + controller + N robots (verifier/chain). In doubles, a probability below the
  //    smallest normal double (about 2e-308) loses digits or becomes 0: the floating-point underflow
  //    flag says whether that happened anywhere in the build or the solve, and the result says so.
  if constexpr (std::is_same_v<Scalar, double>) std::feclearexcept(FE_UNDERFLOW);
  AbsorbingChain<Scalar> chain = build_chain<Scalar>(model, options.build);
  out.states = chain.size();
  out.transitions = chain.transition_count();
  out.build_seconds = chain.build_seconds;
  out.kernel = chain.kernel;
  out.lumped = !chain.representative.empty();
  auto t0 = std::chrono::steady_clock::now();

  // 2-3. Closed classes by graph search, the rest is the transient block; solve it forward for the
  //      absorption probabilities of every state and by the adjoint for the expected number of
  //      rounds started in each state (ChainSolution.cpp).
  ChainSolution<Scalar> sol = solve_chain(chain, options.solver);
  const TransientSystem<Scalar>& sys = sol.sys;
  for (int i = 0; i < chain.size(); ++i)
    if (!sys.can_end[static_cast<std::size_t>(i)]) ++out.stuck_states;
  const int n = sys.size();
  const int start = sol.start;
  out.solver = sol.solver;
  out.residual = sol.residual;
  out.exact = sol.exact;
  const std::vector<Scalar>& visits = sol.visits;
  const Columns<Scalar>& X = sol.forward;
  Scalar ps(0), pf(0), pstuck(1);
  if (start >= 0) {
    ps = X[0][static_cast<std::size_t>(start)];
    pf = X[1][static_cast<std::size_t>(start)];
    pstuck = X[2][static_cast<std::size_t>(start)];
  }
  // else: the initial state is itself in a closed class; the trial is stuck from the start.
  // 4. Two independent routes to the same numbers must agree: the forward solution at the start and
  //    the adjoint's expected visits times the one-round probabilities (the right-hand sides of the
  //    forward solve, read where they are kept instead of copied); and the three sum to 1.
  Scalar ps_adj(0), pf_adj(0), pstuck_adj(start >= 0 ? 0 : 1);
  for (int b = 0; b < n; ++b) {
    const auto i = static_cast<std::size_t>(sys.chain_of[static_cast<std::size_t>(b)]);
    ps_adj += visits[static_cast<std::size_t>(b)] * chain.to_success[i];
    pf_adj += visits[static_cast<std::size_t>(b)] * chain.to_failure[i];
    pstuck_adj += visits[static_cast<std::size_t>(b)] * sys.to_trapped[static_cast<std::size_t>(b)];
  }
  require_close(ps, ps_adj, "P(success) from the forward and the adjoint solve");
  require_close(pf, pf_adj, "P(failure) from the forward and the adjoint solve");
  require_close(pstuck, pstuck_adj, "P(stuck) from the forward and the adjoint solve");
  require_close(Scalar(ps + pf + pstuck), Scalar(1), "P(success) + P(failure) + P(stuck) = 1");
  out.p_success = number(ps);
  out.p_failure = number(pf);
  out.p_stuck = number(pstuck);

  // 5. Per terminal state and per task state, from the expected visits: a task state is entered at
  //    most once per trial, so P(reach u) = [u = start] + sum_i v_i * E[entries into u in a round from i].
  std::vector<Scalar> terminal(static_cast<std::size_t>(model.state_count()), Scalar(0));
  std::vector<Scalar> reach(static_cast<std::size_t>(model.state_count()), Scalar(0));
  reach[static_cast<std::size_t>(model.task.start)] = Scalar(1);
  for (int b = 0; b < n; ++b) {
    int i = sys.chain_of[static_cast<std::size_t>(b)];
    const Scalar& v = visits[static_cast<std::size_t>(b)];
    for (std::int64_t k = chain.success_at.begin[static_cast<std::size_t>(i)]; k < chain.success_at.begin[static_cast<std::size_t>(i) + 1]; ++k)
      terminal[static_cast<std::size_t>(chain.success_at.index[static_cast<std::size_t>(k)])] += v * chain.success_at.value[static_cast<std::size_t>(k)];
    for (std::int64_t k = chain.entries.begin[static_cast<std::size_t>(i)]; k < chain.entries.begin[static_cast<std::size_t>(i) + 1]; ++k)
      reach[static_cast<std::size_t>(chain.entries.index[static_cast<std::size_t>(k)])] += v * chain.entries.value[static_cast<std::size_t>(k)];
  }
  Scalar terminal_total(0);
  for (StateId t : model.task.terminals) {
    out.terminal.emplace_back(t, number(terminal[static_cast<std::size_t>(t)]));
    terminal_total += terminal[static_cast<std::size_t>(t)];
    require_close(reach[static_cast<std::size_t>(t)], terminal[static_cast<std::size_t>(t)], "reach of terminal " + model.state_name(t) + " equals P(ending there)");
  }
  require_close(terminal_total, ps, "the terminal states' probabilities sum to P(success)");
  for (StateId s = 0; s < model.state_count(); ++s) out.reach.push_back(number(reach[static_cast<std::size_t>(s)]));

  // 6. Expected rounds: E[T] = sum_i v_i (finite only when no closed class is reachable), and
  //    E[T 1_success] = sum_k P(T > k, success) = sum_i v_i h_i.
  if (start >= 0 && sys.closed_classes.empty()) {
    Scalar t(0);
    for (const auto& v : visits) t += v;
    out.expected_rounds = number(t);
  }
  if (start >= 0 && is_positive(ps)) {
    Scalar g(0);
    for (int b = 0; b < n; ++b) g += visits[static_cast<std::size_t>(b)] * X[0][static_cast<std::size_t>(b)];
    Scalar e = g / ps;
    out.expected_rounds_success = number(e);
  }
  if constexpr (std::is_same_v<Scalar, double>) {
    // The reader's conversion to double happens before the flag was cleared: a probability the file
    // states below the normal range is found from its exact value instead.
    out.tiny_probability = first_tiny_probability(model);
    out.underflow = std::fetestexcept(FE_UNDERFLOW) != 0 || out.tiny_probability.has_value();
  }
  if (options.horizon) out.horizon = horizon(chain, *options.horizon);
  out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

std::optional<InputError> inexact_distribution(const Model& model) {
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    mpq_class sum(0);
    for (const auto& w : model.world.O.of(s)) sum += w.p.exact();
    if (sum > 1)
      return InputError(model.world.state_loc[static_cast<std::size_t>(s)],
                        "the rational solver needs exact probabilities: the observation probabilities of state '" + model.state_name(s) +
                            "' sum to " + exact_text(sum) + ", more than 1 (write them exactly, e.g. as fractions like 1/3)");
    for (const auto& e : model.world.P.by_state[static_cast<std::size_t>(s)]) {
      mpq_class total(0);
      for (const auto& o : e.outcomes) total += o.p.exact();
      if (total != 1)
        return InputError(e.loc, "the rational solver needs exact probabilities: the outcomes of " + model.action_name(e.action) +
                                     " in state '" + model.state_name(s) + "' sum to " + exact_text(total) +
                                     ", not exactly 1 (write them exactly, e.g. as fractions like 1/3)");
    }
  }
  return std::nullopt;
}

void require_exact_distributions(const Model& model) {
  if (auto e = inexact_distribution(model)) throw *e;
}

AnalysisResult analyze(const Model& model, const AnalysisOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller to analyse (add a `controller:` section, or use mrsc synth)");
  if (options.horizon && *options.horizon < 0) throw InputError("--horizon must be a non-negative number of rounds");
  if (options.solver.kind == solver::SolverKind::Rational) {
    require_exact_distributions(model);
    return run<mpq_class>(model, options);
  }
  return run<double>(model, options);
}

}  // namespace mrsc
