// P(success) as a rational function of named parameters: resolve the names -> build the chain in
// RatFun -> eliminate the states component by component -> check against the rational solver.
#include "mrsc/verifier/analysis/Parametric.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/analysis/Analysis.hpp"
#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"

#include <algorithm>
#include <chrono>

namespace mrsc {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The graph of Q (an edge where the entry is not the zero function) for the component search.
solver::CsrMatrix<double> pattern_of(const AbsorbingChain<RatFun>& chain) {
  solver::CsrMatrix<double> Q;
  Q.n = chain.size();
  Q.row_begin = chain.transitions.begin;
  Q.col.assign(chain.transitions.index.begin(), chain.transitions.index.end());
  Q.val.reserve(chain.transitions.value.size());
  for (const RatFun& q : chain.transitions.value) Q.val.push_back(is_zero(q) ? 0.0 : 1.0);
  return Q;
}

// A component no probability leaves: every member has no exit and every transition stays inside.
bool closed(const AbsorbingChain<RatFun>& chain, const solver::SccResult& scc, int c) {
  for (int i : scc.members(c)) {
    if (!is_zero(chain.exit(i))) return false;
    for (std::int64_t e = chain.transitions.begin[static_cast<std::size_t>(i)]; e < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e)
      if (!is_zero(chain.transitions.value[static_cast<std::size_t>(e)]) &&
          scc.component[static_cast<std::size_t>(chain.transitions.index[static_cast<std::size_t>(e)])] != c)
        return false;
  }
  return true;
}

// Solves the block of component c: (I - Q_CC) x_C = b_C + Q_C,out x_out for both right-hand sides.
void solve_component(const AbsorbingChain<RatFun>& chain, const solver::SccResult& scc, int c, std::vector<RatFun>& xs,
                     std::vector<RatFun>& xf) {
  const auto members = scc.members(c);
  const std::size_t m = members.size();
  auto local_of = [&](int j) -> int {  // members are ascending
    auto it = std::lower_bound(members.begin(), members.end(), j);
    return (it != members.end() && *it == j) ? static_cast<int>(it - members.begin()) : -1;
  };
  // Dense rows [A | bs | bf], A_ii = exit_i + Σ_{j≠i} Q_ij (never 1 − Q_ii: the same function, and the
  // same formula as the numeric solvers, SparseSystem.hpp).
  std::vector<std::vector<RatFun>> rows(m, std::vector<RatFun>(m + 2, RatFun(0)));
  for (std::size_t k = 0; k < m; ++k) {
    const int i = members[k];
    auto& row = rows[k];
    row[k] = chain.exit(i);
    row[m] = chain.to_success[static_cast<std::size_t>(i)];
    row[m + 1] = chain.to_failure[static_cast<std::size_t>(i)];
    for (std::int64_t e = chain.transitions.begin[static_cast<std::size_t>(i)]; e < chain.transitions.begin[static_cast<std::size_t>(i) + 1]; ++e) {
      const int j = chain.transitions.index[static_cast<std::size_t>(e)];
      const RatFun& q = chain.transitions.value[static_cast<std::size_t>(e)];
      if (j == i || is_zero(q)) continue;
      row[k] += q;
      const int l = local_of(j);
      if (l >= 0) {
        row[static_cast<std::size_t>(l)] -= q;
      } else {
        row[m] += q * xs[static_cast<std::size_t>(j)];
        row[m + 1] += q * xf[static_cast<std::size_t>(j)];
      }
    }
  }
  if (m == 1) {
    xs[static_cast<std::size_t>(members[0])] = rows[0][1] / rows[0][0];
    xf[static_cast<std::size_t>(members[0])] = rows[0][2] / rows[0][0];
    return;
  }
  // Gauss-Jordan over the field of rational functions, every entry kept in lowest terms by RatFun.
  // The block is nonsingular at the current point (an M-matrix there, Components.hpp), so its
  // determinant is not the zero function and a pivot that is not the zero function always exists.
  for (std::size_t k = 0; k < m; ++k) {
    std::size_t p = k;
    while (p < m && is_zero(rows[p][k])) ++p;
    if (p == m) throw AnalysisError("internal check failed: a parametric component's block is singular; please report this");
    std::swap(rows[k], rows[p]);
    const RatFun pivot = rows[k][k];
    for (std::size_t col = k; col < m + 2; ++col)
      if (!is_zero(rows[k][col])) rows[k][col] /= pivot;
    for (std::size_t r = 0; r < m; ++r) {
      if (r == k || is_zero(rows[r][k])) continue;
      const RatFun f = rows[r][k];
      for (std::size_t col = k; col < m + 2; ++col)
        if (!is_zero(rows[k][col])) rows[r][col] -= f * rows[k][col];
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    xs[static_cast<std::size_t>(members[k])] = rows[k][m];
    xf[static_cast<std::size_t>(members[k])] = rows[k][m + 1];
  }
}

}  // namespace

RatFunParameters parametric_parameters(const Model& model, const std::vector<std::string>& names) {
  RatFunParameters out;
  for (const Parameter& p : model.parameters) out.names.push_back(p.name);
  out.point = current_point(model);
  for (const std::string& name : names) {
    auto it = std::find(out.names.begin(), out.names.end(), name);
    if (it == out.names.end()) {
      std::string declared;
      for (const std::string& n : out.names) declared += (declared.empty() ? "" : ", ") + n;
      throw InputError(SourceLoc{model.file, 0, 0}, "--parametric " + name + ": the model declares no parameter '" + name + "' (" +
                                                        (declared.empty() ? std::string("it declares none") : "it declares " + declared) + ")");
    }
    const int k = static_cast<int>(it - out.names.begin());
    if (std::find(out.free.begin(), out.free.end(), k) != out.free.end())
      throw InputError(SourceLoc{model.file, 0, 0}, "--parametric names '" + name + "' twice");
    out.free.push_back(k);
  }
  if (out.free.empty()) throw InputError(SourceLoc{model.file, 0, 0}, "--parametric needs at least one parameter name");
  // An expression that is identically constant as a function of the free parameters, as
  // (1 - place_flush) + place_flush, does not depend on them whatever its text: it is that constant at
  // every point, so it cannot change the chain's shape. Its normal form (RatFun) says so exactly.
  RatFunScope scope(out);
  for_each_probability(model, [&](const Probability& p) {
    const Expression* e = p.expression();
    if (!e) return;
    const std::vector<int> used = e->parameters_used();
    std::string named;
    for (int k : out.free)
      if (std::find(used.begin(), used.end(), k) != used.end()) named = out.names[static_cast<std::size_t>(k)];
    if (named.empty() || !(p.is_zero() || p.is_one())) return;
    if (ratfun_of(p).is_constant()) return;
    throw InputError(SourceLoc{model.file, 0, 0}, "the probability '" + e->text() + "' depends on " + named + " and is " + (p.is_zero() ? "0" : "1") +
                              " at the current point: there the chain has fewer transitions than at the points next to it, so "
                              "no one rational function describes P(success) around it; give the parameters other values (--param)");
  });
  return out;
}

AbsorbingChain<RatFun> build_parametric_chain(const Model& model, const ParametricOptions& options, RatFunParameters& parameters) {
  parameters = parametric_parameters(model, options.parameters);
  RatFunScope scope(parameters);
  return build_chain<RatFun>(model, options.build);
}

ParametricSolution solve_parametric(const AbsorbingChain<RatFun>& chain, const StopCondition* stop) {
  const solver::SccResult scc = solver::transient_components(pattern_of(chain));
  std::vector<RatFun> xs(static_cast<std::size_t>(chain.size())), xf(xs);
  for (int c = 0; c < scc.count; ++c) {  // successors first: every x_j a component needs is known
    if (stop) stop->report(Progress{"eliminating states", "components", static_cast<std::uint64_t>(c), static_cast<std::uint64_t>(scc.count)});
    if (closed(chain, scc, c)) continue;  // a closed class: never absorbed, x = 0
    solve_component(chain, scc, c, xs, xf);
  }
  ParametricSolution out;
  out.p_success = xs[static_cast<std::size_t>(chain.initial)];
  out.p_failure = xf[static_cast<std::size_t>(chain.initial)];
  out.components = scc.count;
  out.largest_component = scc.largest();
  return out;
}

ParametricResult parametric_analysis(const Model& model, const ParametricOptions& options) {
  ParametricResult r;
  auto t0 = std::chrono::steady_clock::now();
  const AbsorbingChain<RatFun> chain = build_parametric_chain(model, options, r.parameters);
  r.build_seconds = seconds_since(t0);
  r.states = chain.size();
  r.transitions = chain.transition_count();
  t0 = std::chrono::steady_clock::now();
  const ParametricSolution s = solve_parametric(chain, options.build.stop);
  r.solve_seconds = seconds_since(t0);
  r.p_success = s.p_success;
  r.p_failure = s.p_failure;
  r.components = s.components;
  r.largest_component = s.largest_component;
  for (int k : r.parameters.free) r.point.push_back(r.parameters.point.empty() ? mpq_class(0) : r.parameters.point[static_cast<std::size_t>(k)]);
  r.p_success_at_point = r.p_success.evaluate(r.parameters, r.point);
  r.p_failure_at_point = r.p_failure.evaluate(r.parameters, r.point);
  if (options.check) {
    // The independent method: the mpq chain at the current point and the rational solver.
    t0 = std::chrono::steady_clock::now();
    AnalysisOptions exact;
    exact.solver.kind = solver::SolverKind::Rational;
    exact.build = options.build;
    exact.build.max_states = std::max<std::uint64_t>(options.build.max_states, static_cast<std::uint64_t>(r.states));
    const AnalysisResult a = analyze(model, exact);
    if (!a.p_success.exact || *a.p_success.exact != r.p_success_at_point || !a.p_failure.exact || *a.p_failure.exact != r.p_failure_at_point)
      throw AnalysisError("internal check failed: the rational function of P(success) gives " + r.p_success_at_point.get_str() +
                          " at the current point, the rational solver " + (a.p_success.exact ? a.p_success.exact->get_str() : "no exact value") +
                          " (P(failure): " + r.p_failure_at_point.get_str() + " vs " +
                          (a.p_failure.exact ? a.p_failure.exact->get_str() : "none") + "); please report this");
    r.checked = true;
    r.check_seconds = seconds_since(t0);
  }
  return r;
}

}  // namespace mrsc
