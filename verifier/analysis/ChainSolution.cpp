// The forward and adjoint solves of the exact analysis, with one solver adapter per number type
// (make_solver for doubles, the RationalSolver for GMP rationals) and no answer without a verdict.
#include "mrsc/verifier/analysis/ChainSolution.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"

#include <future>
#include <memory>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>
#include <sstream>

namespace mrsc {
namespace {

using solver::Columns;

template <class Scalar>
struct Solver;

template <>
struct Solver<double> {
  explicit Solver(const solver::SolverOptions& o) : options(o), impl(solver::make_solver(o)) {}
  // Both solves of one system: checked once (check_system), then the forward solve here and the
  // adjoint after it on the same solver, or on a second solver of its own side by side on a second
  // thread (side_by_side); each solver keeps its own workspaces, and the answers are the same bit
  // for bit either way.
  // B is the caller's to give up: one after the other, the adjoint's answer Y is written into the
  // storage of B's last column once the forward solve is done with it, and its first column is the
  // adjoint residual's scratch (fresh pages cost more than the solve's arithmetic on them,
  // docs/performance.md).
  std::pair<solver::SolveResult, solver::SolveResult> both(const TransientSystem<double>& s, Columns<double>& B,
                                                           Columns<double>& X, const Columns<double>& C,
                                                           Columns<double>& Y) {
    auto checked = solver::check_system(s.Q, s.exit, s.components, options);
    if (auto* refused = std::get_if<solver::SolveResult>(&checked)) return {*refused, *refused};
    const solver::CheckedSystem& system = std::get<solver::CheckedSystem>(checked);
    if (!side_by_side(s.Q.nonzeros())) {  // one solver, whose workspaces the adjoint solve reuses
      solver::SolveResult r = impl->solve(system, B, X);
      if (!r.ok()) return {r, r};
      Y.assign(1, std::move(B.back()));  // overwritten with C by the sweep before it is read
      impl->lend_storage(std::move(B.front()));  // the adjoint residual's scratch
      return {r, impl->solve_transposed(system, C, Y)};
    }
    std::unique_ptr<solver::LinearSolver> second = solver::make_solver(options);
    // std::async: an exception of the adjoint (StoppedError from --time-limit) reaches this thread.
    auto adjoint = std::async(std::launch::async, [&] { return second->solve_transposed(system, C, Y); });
    solver::SolveResult r;
    try {
      r = impl->solve(system, B, X);
    } catch (...) {
      adjoint.wait();
      throw;
    }
    return {r, adjoint.get()};
  }
  // Measured on Task 1 + Table 5.2 (docs/performance.md): side by side, 4 M transitions solved in
  // 50-59 ms instead of 64-71 ms, but 1 M in 18-20 ms instead of 16-17 ms (the second thread's start
  // and its fresh pages cost more than half a small solve): with threads 0 (as many as the machine
  // has) one thread below 2 M transitions; threads > 1 asks for two whatever the size.
  static constexpr std::int64_t kSideBySideFrom = 2'000'000;
  bool side_by_side(std::int64_t transitions) const {
    if (options.threads == 1) return false;
    if (options.threads > 1) return true;
    return transitions >= kSideBySideFrom && std::thread::hardware_concurrency() > 1;
  }
  solver::SolveResult adjoint(const solver::CsrMatrix<double>& Q, const std::vector<double>& exit, const Columns<double>& C, Columns<double>& Y) {
    return impl->solve_transposed(Q, exit, C, Y);
  }
  std::string name() const { return std::string(impl->name()); }
  solver::SolverOptions options;
  std::unique_ptr<solver::LinearSolver> impl;
};

template <>
struct Solver<mpq_class> {
  // Rationals are checked exactly: every row of the chain sums to exactly 1.
  static solver::SolverOptions exact_rows(solver::SolverOptions o) {
    o.row_sum_tolerance = 0.0;
    return o;
  }
  explicit Solver(const solver::SolverOptions& o) : impl(exact_rows(o)) {}
  // Rationals one after the other: each solve checks the system exactly itself.
  std::pair<solver::SolveResult, solver::SolveResult> both(const TransientSystem<mpq_class>& s,
                                                           Columns<mpq_class>& B, Columns<mpq_class>& X,
                                                           const Columns<mpq_class>& C, Columns<mpq_class>& Y) {
    solver::SolveResult r = impl.solve(s.own, s.exit, s.components, B, X);
    return {r, r.ok() ? impl.solve_transposed(s.own, s.exit, s.components, C, Y) : r};
  }
  std::string name() const { return "rational"; }
  solver::RationalSolver impl;
};

void require_ok(const solver::SolveResult& r, const std::string& solver, const std::string& what) {
  if (r.ok()) return;
  std::ostringstream o;
  o << "the " << solver << " solver did not solve " << what << ": " << solver::to_string(r.status);
  if (!r.detail.empty()) o << " (" << r.detail << ")";
  if (r.status == solver::SolveStatus::ResidualTooLarge) o << "; residual " << r.residual;
  o << ". No answer is given; try --solver lu or --solver rational";
  throw AnalysisError(o.str());
}

}  // namespace

template <class Scalar>
ChainSolution<Scalar> solve_chain(const AbsorbingChain<Scalar>& chain, const solver::SolverOptions& options) {
  ChainSolution<Scalar> out;
  out.sys = transient_system(chain);
  const TransientSystem<Scalar>& sys = out.sys;
  const int n = sys.size();
  out.start = sys.block_of[static_cast<std::size_t>(chain.initial)];
  Solver<Scalar> solver(options);
  out.solver = solver.name();
  if (out.start < 0) {  // the initial state is trapped: nothing to solve, no state is visited
    out.visits.assign(static_cast<std::size_t>(n), Scalar(0));
    return out;
  }

  // Without a closed class nothing is trapped: the third right-hand side is 0, and so is its solution,
  // exactly (x = 0 solves (I - Q) x = 0 with residual 0, and the sweep would compute +0.0 for every
  // state). In doubles it is set instead of solved: no copy of it, a third less of the forward sweep,
  // the same bits. Rationals solve all three.
  const bool nothing_trapped = std::is_same_v<Scalar, double> && sys.closed_classes.empty();
  Columns<Scalar> B(nothing_trapped ? 2 : 3, std::vector<Scalar>(static_cast<std::size_t>(n), Scalar(0)));
  for (int b = 0; b < n; ++b) {
    int i = sys.chain_of[static_cast<std::size_t>(b)];
    B[0][static_cast<std::size_t>(b)] = chain.to_success[static_cast<std::size_t>(i)];
    B[1][static_cast<std::size_t>(b)] = chain.to_failure[static_cast<std::size_t>(i)];
    if (!nothing_trapped) B[2][static_cast<std::size_t>(b)] = sys.to_trapped[static_cast<std::size_t>(b)];
  }
  // Both solves take the components of the chain's own search (TransientSystem.cpp): the chain is
  // searched once, and in doubles checked once for both.
  Columns<Scalar> C(1, std::vector<Scalar>(static_cast<std::size_t>(n), Scalar(0))), Y;
  C[0][static_cast<std::size_t>(out.start)] = Scalar(1);
  const auto [r, r2] = solver.both(sys, B, out.forward, C, Y);
  require_ok(r, out.solver, "(I - Q) x = b for the absorption probabilities");
  require_ok(r2, out.solver, "(I - Q)^T v = e_start for the expected visits");
  if (nothing_trapped) {  // the zero solution in C's storage (C is e_start: zero but at the start)
    C[0][static_cast<std::size_t>(out.start)] = Scalar(0);
    out.forward.push_back(std::move(C[0]));
  }
  out.visits = std::move(Y[0]);
  out.residual = std::max(r.residual, r2.residual);
  out.exact = r.exact && r2.exact;
  return out;
}

std::vector<double> solve_visits(const solver::CsrMatrix<double>& Q, const std::vector<double>& exit,
                                 const std::vector<double>& entrance, const solver::SolverOptions& options) {
  Solver<double> solver(options);
  Columns<double> C{entrance}, Y;
  auto r = solver.adjoint(Q, exit, C, Y);
  require_ok(r, solver.name(), "the expected visits of one task state's block");
  return std::move(Y[0]);
}

template ChainSolution<double> solve_chain<double>(const AbsorbingChain<double>&, const solver::SolverOptions&);
template ChainSolution<mpq_class> solve_chain<mpq_class>(const AbsorbingChain<mpq_class>&, const solver::SolverOptions&);

}  // namespace mrsc
