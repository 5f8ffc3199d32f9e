// Solve time of each linear-solver backend on growing chains: task-DAG-like (single-state components
// with self-loops) and clustered (strongly connected blocks of 20 states), and on a real chain (Task 1).
// docs/performance.md quotes it.
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/verifier/analysis/ChainSolution.hpp"
#include "mrsc/verifier/chain/AbsorbingChain.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>

using namespace mrsc::solver;

namespace {

struct System {
  CsrMatrix<double> Q;
  std::vector<double> exit;
};

// n states in blocks of `block` (1 = a task chain: each state waits on a self-loop, then moves one or
// two states on, or fails out); a block > 1 is strongly connected by a ring and chords, like a
// formation the robots can fall back in. Deterministic for a given (n, block).
System make_chain(int n, int block) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(n) * 7919 + static_cast<std::uint64_t>(block));
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  System s;
  s.Q.n = n;
  s.Q.row_begin.push_back(0);
  s.exit.resize(n);
  for (int i = 0; i < n; ++i) {
    const int first = i / block * block;
    const int size = std::min(block, n - first);
    std::map<int, double> row;
    row[i] = 4.0 * weight(rng);  // waiting
    if (size > 1) {
      row[first + (i - first + 1) % size] += weight(rng);
      row[first + static_cast<int>(rng() % static_cast<unsigned>(size))] += weight(rng);
    }
    const int next = first + size;
    if (next < n) row[next] += weight(rng);
    if (next + 1 < n) row[next + 1] += weight(rng);
    const double fail = 0.1 * weight(rng) + (next >= n ? 1.0 : 0.0);
    double total = fail;
    for (const auto& [j, w] : row) total += w;
    for (const auto& [j, w] : row) {
      s.Q.col.push_back(j);
      s.Q.val.push_back(w / total);
    }
    s.exit[i] = fail / total;
    s.Q.row_begin.push_back(s.Q.nonzeros());
  }
  return s;
}

// The three right-hand sides of analyze's forward solve (success, failure, trapped): here each
// state's exit split 60/40 and a third column of zeros with a few ones.
Columns<double> three_columns(const System& s) {
  Columns<double> B(3, std::vector<double>(s.Q.n, 0.0));
  for (int i = 0; i < s.Q.n; ++i) {
    B[0][i] = 0.6 * s.exit[i];
    B[1][i] = 0.4 * s.exit[i];
    B[2][i] = i % 97 == 0 ? 1.0 : 0.0;
  }
  return B;
}

void BM_Solve(benchmark::State& state, SolverKind kind, int block) {
  const int n = static_cast<int>(state.range(0));
  const System s = make_chain(n, block);
  const Columns<double> B{std::vector<double>(n, 1.0)};  // expected steps
  SolverOptions options;
  options.kind = kind;
  const auto solver = make_solver(options);
  Columns<double> X;
  for (auto _ : state) {
    const SolveResult result = solver->solve(s.Q, s.exit, B, X);
    if (!result.ok()) {
      state.SkipWithError(result.detail.c_str());
      break;
    }
    benchmark::DoNotOptimize(X.data());
  }
  state.SetComplexityN(n);
  state.counters["nnz"] = static_cast<double>(s.Q.nonzeros());
}

// One forward solve with analyze's three right-hand sides, the solver finding the components itself
// (its workspaces are kept between iterations, as they are between the solves of one analysis).
void BM_Solve3(benchmark::State& state, SolverKind kind, int block) {
  const int n = static_cast<int>(state.range(0));
  const System s = make_chain(n, block);
  const Columns<double> B = three_columns(s);
  SolverOptions options;
  options.kind = kind;
  const auto solver = make_solver(options);
  Columns<double> X;
  for (auto _ : state) {
    const SolveResult result = solver->solve(s.Q, s.exit, B, X);
    if (!result.ok()) {
      state.SkipWithError(result.detail.c_str());
      break;
    }
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["nnz"] = static_cast<double>(s.Q.nonzeros());
}

void BM_SolveTransposed(benchmark::State& state, SolverKind kind, int block) {
  const int n = static_cast<int>(state.range(0));
  const System s = make_chain(n, block);
  Columns<double> C{std::vector<double>(n, 0.0)};
  C[0][0] = 1.0;  // expected visits from the start
  SolverOptions options;
  options.kind = kind;
  const auto solver = make_solver(options);
  Columns<double> Y;
  for (auto _ : state) {
    const SolveResult result = solver->solve_transposed(s.Q, s.exit, C, Y);
    if (!result.ok()) {
      state.SkipWithError(result.detail.c_str());
      break;
    }
    benchmark::DoNotOptimize(Y.data());
  }
  state.SetComplexityN(n);
}

// Exact rationals from the model's short decimals (p/100), which keeps the numbers small, as in a real
// model file; doubles as rationals (RationalDoubleSolver) grow by ~53 bits per step along a chain.
void BM_RationalExactInput(benchmark::State& state, int block) {
  const int n = static_cast<int>(state.range(0));
  const System s = make_chain(n, block);
  CsrMatrix<mpq_class> Q{n, s.Q.row_begin, s.Q.col, {}};
  std::vector<mpq_class> exit(n);
  for (int i = 0; i < n; ++i) {
    mpq_class sum = 0;
    for (std::int64_t e = s.Q.row_begin[i]; e < s.Q.row_begin[i + 1]; ++e) {
      mpq_class p(static_cast<long>(s.Q.val[e] * 90), 100);  // below the double, so the exit stays > 0
      p.canonicalize();
      sum += p;
      Q.val.push_back(p);
    }
    exit[i] = 1 - sum;
  }
  const Columns<mpq_class> B{std::vector<mpq_class>(n, 1)};
  const RationalSolver solver;
  Columns<mpq_class> X;
  for (auto _ : state) {
    const SolveResult result = solver.solve(Q, exit, B, X);
    if (!result.ok()) {
      state.SkipWithError(result.detail.c_str());
      break;
    }
  }
  state.SetComplexityN(n);
}

// A real chain: Construction Task 1 with the internal-state controller of Table 5.2 (the chain that
// docs/performance.md also sets beside PRISM), built once. Timed: everything analyze does from the
// built chain to the solved systems (solve_chain: closed classes and the transient block, the forward
// solve with three right-hand sides, the adjoint one).
void BM_Task1SolveChain(benchmark::State& state) {
  mrsc::Model model =
      mrsc::read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/construction/task1-dact-is-nocomm.yaml").model;
  model.robots = static_cast<int>(state.range(0));
  const mrsc::AbsorbingChain<double> chain = mrsc::build_chain<double>(model, mrsc::BuildOptions{});
  const SolverOptions options;
  for (auto _ : state) {
    const mrsc::ChainSolution<double> solution = mrsc::solve_chain(chain, options);
    const double& p = solution.forward[0][static_cast<std::size_t>(solution.start)];
    benchmark::DoNotOptimize(p);
  }
  state.counters["states"] = chain.size();
  state.counters["transitions"] = static_cast<double>(chain.transition_count());
}

// The same solve as `mrsc analyze` meets it: right after the build on every hardware thread (analyze's
// default), on a chain whose arrays are fresh (not in cache, not yet touched by a solve). The build is
// outside the timing; docs/performance.md sets this one beside PRISM's.
void BM_Task1SolveChainCold(benchmark::State& state) {
  mrsc::Model model =
      mrsc::read_model_file(std::string(MRSC_SOURCE_DIR) + "/examples/construction/task1-dact-is-nocomm.yaml").model;
  model.robots = static_cast<int>(state.range(0));
  const SolverOptions options;
  mrsc::BuildOptions build;
  build.threads = 0;
  std::int64_t transitions = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto chain = std::make_unique<mrsc::AbsorbingChain<double>>(mrsc::build_chain<double>(model, build));
    transitions = chain->transition_count();
    state.ResumeTiming();
    const mrsc::ChainSolution<double> solution = mrsc::solve_chain(*chain, options);
    const double& p = solution.forward[0][static_cast<std::size_t>(solution.start)];
    benchmark::DoNotOptimize(p);
    state.PauseTiming();
    chain.reset();
    state.ResumeTiming();
  }
  state.counters["transitions"] = static_cast<double>(transitions);
}

constexpr int kChain = 1;
constexpr int kClustered = 20;

}  // namespace

BENCHMARK_CAPTURE(BM_Solve, topological_chain, SolverKind::Topological, kChain)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, lu_chain, SolverKind::Lu, kChain)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, iterative_chain, SolverKind::Iterative, kChain)
    ->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, rational_chain, SolverKind::Rational, kChain)
    ->RangeMultiplier(10)->Range(100, 1000)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_Solve, topological_clustered, SolverKind::Topological, kClustered)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, lu_clustered, SolverKind::Lu, kClustered)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, iterative_clustered, SolverKind::Iterative, kClustered)
    ->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_Solve, rational_clustered, SolverKind::Rational, kClustered)
    ->RangeMultiplier(10)->Range(100, 1000)->Unit(benchmark::kMillisecond);

// The targets of issue 10: a chain of 1M transitions (333 334 states of 3 entries each) and clustered
// 1M states, three right-hand sides.
BENCHMARK_CAPTURE(BM_Solve3, topological_chain, SolverKind::Topological, kChain)
    ->Arg(333334)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Solve3, topological_clustered, SolverKind::Topological, kClustered)
    ->Arg(1000000)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_SolveTransposed, topological_chain, SolverKind::Topological, kChain)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_SolveTransposed, topological_clustered, SolverKind::Topological, kClustered)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();

BENCHMARK(BM_Task1SolveChain)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Task1SolveChainCold)->Arg(10)->Arg(12)->Iterations(5)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_RationalExactInput, chain, kChain)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RationalExactInput, clustered, kClustered)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
