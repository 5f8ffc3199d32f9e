// The transient block of a real chain carries the components of the chain's one search (closed classes
// removed), and solve_chain's answers with them equal a solve that searches again by itself.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"
#include "mrsc/verifier/analysis/TransientSystem.hpp"
#include "mrsc/verifier/solver/Components.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace mrsc;

namespace {
Model model_of(const std::string& file, int robots) {
  Model m = read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/" + file).model;
  m.robots = robots;
  return m;
}

solver::CsrMatrix<double> copy_of(const solver::CsrView<double>& Q) {
  const auto nnz = static_cast<std::size_t>(Q.nonzeros());
  return {Q.n, std::vector<std::int64_t>(Q.row_begin, Q.row_begin + Q.n + 1), std::vector<int>(Q.col, Q.col + nnz),
          std::vector<double>(Q.val, Q.val + nnz)};
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}
}  // namespace

TEST_CASE("The transient block's components are exactly those of its Q, closed classes removed") {
  const auto [file, robots] = GENERATE(table<std::string, int>({{"construction/task1-dact-is-nocomm.yaml", 3},
                                                                  {"aliasing/communication.yaml", 1},
                                                                  {"aliasing/communication.yaml", 3},
                                                                  {"tracker/tracker8.yaml", 4}}));
  INFO(file << " with " << robots << " robots");
  const AbsorbingChain<double> chain = build_chain<double>(model_of(file, robots), BuildOptions{});
  const TransientSystem<double> sys = transient_system(chain);
  REQUIRE(solver::components_misfit(sys.Q, sys.components) == std::nullopt);
  REQUIRE(sys.components.count == solver::transient_components(copy_of(sys.Q)).count);
  // Without closed classes the block is the chain itself, viewed in place rather than copied.
  if (sys.closed_classes.empty()) {
    CHECK(sys.Q.col == chain.transitions.index.data());
    CHECK(sys.own.nonzeros() == 0);
  } else {
    CHECK(sys.Q.col == sys.own.col.data());
  }
}

TEST_CASE("solve_chain with the chain's components gives what a solver searching by itself gives") {
  const Model m = model_of("construction/task1-dact-is-nocomm.yaml", 3);
  const AbsorbingChain<double> chain = build_chain<double>(m, BuildOptions{});
  const solver::SolverKind kind = GENERATE(solver::SolverKind::Topological, solver::SolverKind::Lu);
  solver::SolverOptions options;
  options.kind = kind;
  const ChainSolution<double> sol = solve_chain(chain, options);
  REQUIRE(sol.start >= 0);

  const TransientSystem<double>& sys = sol.sys;
  solver::Columns<double> B(3, std::vector<double>(static_cast<std::size_t>(sys.size())));
  for (int b = 0; b < sys.size(); ++b) {
    const auto i = static_cast<std::size_t>(sys.chain_of[static_cast<std::size_t>(b)]);
    B[0][static_cast<std::size_t>(b)] = chain.to_success[i];
    B[1][static_cast<std::size_t>(b)] = chain.to_failure[i];
    B[2][static_cast<std::size_t>(b)] = sys.to_trapped[static_cast<std::size_t>(b)];
  }
  solver::Columns<double> X, Y;
  solver::Columns<double> C(1, std::vector<double>(static_cast<std::size_t>(sys.size()), 0.0));
  C[0][static_cast<std::size_t>(sol.start)] = 1.0;
  const auto fresh = solver::make_solver(options);
  const solver::CsrMatrix<double> Q = copy_of(sys.Q);  // a plain matrix: the solver searches by itself
  REQUIRE(fresh->solve(Q, sys.exit, B, X).ok());
  REQUIRE(solver::make_solver(options)->solve_transposed(Q, sys.exit, C, Y).ok());
  for (std::size_t r = 0; r < 3; ++r) REQUIRE(largest_difference(sol.forward[r], X[r]) <= 1e-14);
  REQUIRE(largest_difference(sol.visits, Y[0]) <= 1e-12);
}

TEST_CASE("solve_chain in rationals with the chain's components is exact") {
  const AbsorbingChain<mpq_class> chain =
      build_chain<mpq_class>(model_of("construction/task1-dact-is-nocomm.yaml", 2), BuildOptions{});
  solver::SolverOptions options;
  options.kind = solver::SolverKind::Rational;
  const ChainSolution<mpq_class> sol = solve_chain(chain, options);
  REQUIRE(sol.exact);
  REQUIRE(sol.start >= 0);
  const mpq_class total = sol.forward[0][static_cast<std::size_t>(sol.start)] +
                          sol.forward[1][static_cast<std::size_t>(sol.start)] +
                          sol.forward[2][static_cast<std::size_t>(sol.start)];
  REQUIRE(total == 1);
}
