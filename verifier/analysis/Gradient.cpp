// Builds the chain in dual numbers, solves its value part once forward (h = P(success) from each
// state, t = expected rounds) and once by the adjoint (v = expected visits), then contracts the
// derivative rows: dP = sum_i v_i (sum_j dQ_ij h_j + db_i), dE = sum_i v_i sum_j dQ_ij t_j.
#include "mrsc/verifier/analysis/Gradient.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"
#include "mrsc/verifier/chain/Dual.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"

namespace mrsc {
namespace {

AbsorbingChain<double> values_of(const AbsorbingChain<Dual>& c) {
  AbsorbingChain<double> out;
  out.robots = c.robots;
  out.istates = c.istates;
  out.initial = c.initial;
  out.task_state = c.task_state;
  out.counts = c.counts;
  for (const auto& x : c.to_success) out.to_success.push_back(x.v);
  for (const auto& x : c.to_failure) out.to_failure.push_back(x.v);
  // Transitions whose value is 0 (their derivative is not) are not transitions of the chain at
  // this point; they only matter through dQ below.
  out.transitions.begin = {0};
  for (int i = 0; i < c.size(); ++i) {
    for (auto k = c.transitions.begin[static_cast<std::size_t>(i)]; k < c.transitions.begin[static_cast<std::size_t>(i) + 1]; ++k)
      if (c.transitions.value[static_cast<std::size_t>(k)].v > 0) {
        out.transitions.index.push_back(c.transitions.index[static_cast<std::size_t>(k)]);
        out.transitions.value.push_back(c.transitions.value[static_cast<std::size_t>(k)].v);
      }
    out.transitions.begin.push_back(static_cast<std::int64_t>(out.transitions.value.size()));
  }
  out.success_at.begin.assign(static_cast<std::size_t>(c.size()) + 1, 0);
  out.entries.begin.assign(static_cast<std::size_t>(c.size()) + 1, 0);
  out.failure_begin.assign(static_cast<std::size_t>(c.size()) + 1, 0);
  return out;
}

double d_at(const Dual& x, std::size_t k) { return k < x.d.size() ? x.d[k] : 0.0; }

}  // namespace

GradientResult success_gradient(const Model& model, const std::vector<RuleRef>& parameters, const GradientOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller");
  if (options.solver.kind == solver::SolverKind::Rational) throw InputError("gradients use a double solver");
  const Controller& c = *model.controller;
  RuleParameters rp;
  rp.istate.assign(c.istate.size(), -1);
  rp.comm.assign(c.comm.size(), -1);
  rp.act.assign(c.act.size(), -1);
  rp.count = static_cast<int>(parameters.size());
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const RuleRef& r = parameters[k];
    std::vector<int>& list = r.kind == RuleRef::Kind::Act ? rp.act : r.kind == RuleRef::Kind::IState ? rp.istate : rp.comm;
    if (r.index < 0 || static_cast<std::size_t>(r.index) >= list.size()) throw InputError("a gradient parameter names a rule that does not exist");
    list[static_cast<std::size_t>(r.index)] = static_cast<int>(k);
  }
  BuildOptions build = options.build;
  build.parameters = &rp;
  AbsorbingChain<Dual> dc = build_chain<Dual>(model, build);
  AbsorbingChain<double> chain = values_of(dc);
  ChainSolution<double> sol = solve_chain(chain, options.solver);
  const auto& sys = sol.sys;
  const std::size_t P = parameters.size();

  GradientResult out;
  out.states = chain.size();
  out.d_success.assign(P, 0.0);
  if (options.horizon) {
    // P(success within K) = sum_{k<K} pi_k b, pi_{k+1} = pi_k Q, carried in dual numbers.
    std::vector<Dual> pi(static_cast<std::size_t>(dc.size())), next(pi.size());
    pi[static_cast<std::size_t>(dc.initial)] = Dual(1.0);
    Dual within(0.0);
    for (long round = 0; round < *options.horizon; ++round) {
      for (auto& x : next) x = Dual(0.0);
      bool any = false;
      for (int i = 0; i < dc.size(); ++i) {
        const Dual& p = pi[static_cast<std::size_t>(i)];
        if (is_zero(p)) continue;
        any = true;
        within += p * dc.to_success[static_cast<std::size_t>(i)];
        for (auto e = dc.transitions.begin[static_cast<std::size_t>(i)]; e < dc.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e)
          next[static_cast<std::size_t>(dc.transitions.index[static_cast<std::size_t>(e)])] += p * dc.transitions.value[static_cast<std::size_t>(e)];
      }
      pi.swap(next);
      if (!any) break;
    }
    out.p_within = within.v;
    out.d_within.assign(P, 0.0);
    for (std::size_t k = 0; k < P; ++k) out.d_within[k] = d_at(within, k);
  }
  if (sol.start < 0) return out;
  out.p_success = sol.forward[0][static_cast<std::size_t>(sol.start)];
  auto h = [&](int j) {
    int b = sys.block_of[static_cast<std::size_t>(j)];
    return b < 0 ? 0.0 : sol.forward[0][static_cast<std::size_t>(b)];
  };

  // Expected rounds t = (I - Q)^{-1} 1, when finite.
  std::vector<double> t;
  if (sys.closed_classes.empty()) {
    auto s = solver::make_solver(options.solver);
    solver::Columns<double> ones(1, std::vector<double>(static_cast<std::size_t>(sys.size()), 1.0)), X;
    auto r = s->solve(sys.Q, sys.exit, sys.components, ones, X);
    if (!r.ok()) throw AnalysisError("the " + std::string(s->name()) + " solver did not solve (I - Q) t = 1 for the expected rounds: " + r.detail);
    t = X[0];
    double e = 0;
    for (double v : sol.visits) e += v;
    out.expected_rounds = e;
    out.d_expected_rounds.assign(P, 0.0);
  }
  for (int b = 0; b < sys.size(); ++b) {
    int i = sys.chain_of[static_cast<std::size_t>(b)];
    double v = sol.visits[static_cast<std::size_t>(b)];
    if (v == 0.0) continue;
    const Dual& bs = dc.to_success[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < P; ++k) out.d_success[k] += v * d_at(bs, k);
    for (auto e = dc.transitions.begin[static_cast<std::size_t>(i)]; e < dc.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e) {
      const Dual& q = dc.transitions.value[static_cast<std::size_t>(e)];
      if (q.d.empty()) continue;
      int j = dc.transitions.index[static_cast<std::size_t>(e)];
      double hj = h(j);
      for (std::size_t k = 0; k < P; ++k) out.d_success[k] += v * q.d[k] * hj;
      if (!t.empty()) {
        int bj = sys.block_of[static_cast<std::size_t>(j)];
        double tj = bj < 0 ? 0.0 : t[static_cast<std::size_t>(bj)];
        for (std::size_t k = 0; k < P; ++k) out.d_expected_rounds[k] += v * q.d[k] * tj;
      }
    }
  }

  return out;
}

}  // namespace mrsc
