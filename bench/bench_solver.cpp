// Solve time of each linear-solver backend on growing chains: task-DAG-like (single-state components
// with self-loops) and clustered (strongly connected blocks of 20 states). docs/performance.md quotes it.
#include "verifier/solver/RationalSolver.hpp"
#include "verifier/solver/SolverFactory.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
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

BENCHMARK_CAPTURE(BM_SolveTransposed, topological_chain, SolverKind::Topological, kChain)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK_CAPTURE(BM_SolveTransposed, topological_clustered, SolverKind::Topological, kClustered)
    ->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity();

BENCHMARK_CAPTURE(BM_RationalExactInput, chain, kChain)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RationalExactInput, clustered, kClustered)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
