// Model checking on the moment chain as PRISM does it for a DTMC: labels per moment, graph search for
// the states with probability 0 and 1, one linear solve (or a forward iteration over rounds) for the rest.
#include "mrsc/verifier/analysis/PropertyCheck.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/verifier/solver/RationalSolver.hpp"
#include "mrsc/verifier/solver/SolverFactory.hpp"

#include <algorithm>
#include <chrono>
#include <cfenv>
#include <cmath>
#include <deque>
#include <sstream>
#include <type_traits>

namespace mrsc {
namespace {

using solver::Columns;
using solver::CsrMatrix;

Number number(double x) { return Number{x, std::nullopt}; }
Number number(const mpq_class& x) { return Number{x.get_d(), x}; }

// Robots holding internal state m at the start of chain state i's round: the one place that reads
// the chain's counts (a chain whose counts are per class of internal states would sum them here).
template <class Scalar>
std::uint32_t robots_in(const AbsorbingChain<Scalar>& chain, int i, IStateId m) {
  // Counts are per class (role, internal state): the robots in m over every role.
  std::uint32_t n = 0;
  for (int r = 0; r < chain.roles; ++r) n += chain.counts_of(i)[r * chain.istates + m];
  return n;
}

// The linear solve of the analysis (the same backends and input and residual checks), and the
// same refusal to answer when it fails.
solver::SolveResult solve(const CsrMatrix<double>& Q, const std::vector<double>& exit, const Columns<double>& B, Columns<double>& X,
                          const solver::SolverOptions& o, std::string& name) {
  auto s = solver::make_solver(o);
  name = std::string(s->name());
  return s->solve(Q, exit, B, X);
}
solver::SolveResult solve(const CsrMatrix<mpq_class>& Q, const std::vector<mpq_class>& exit, const Columns<mpq_class>& B,
                          Columns<mpq_class>& X, const solver::SolverOptions& o, std::string& name) {
  solver::SolverOptions exact = o;
  exact.row_sum_tolerance = 0.0;  // the moment chain's rows sum to exactly 1 in rationals
  name = "rational";
  return solver::RationalSolver(exact).solve(Q, exit, B, X);
}

void require_ok(const solver::SolveResult& r, const std::string& solver, const std::string& what) {
  if (r.ok()) return;
  std::ostringstream o;
  o << "the " << solver << " solver did not solve " << what << ": " << solver::to_string(r.status);
  if (!r.detail.empty()) o << " (" << r.detail << ")";
  if (r.status == solver::SolveStatus::ResidualTooLarge) o << "; residual " << r.residual;
  o << ". No answer is given; try --solver lu or --solver rational";
  throw AnalysisError(o.str());
}

template <class Scalar>
class Checker {
public:
  Checker(const AbsorbingChain<Scalar>& chain, const MomentChain<Scalar>& mc, const solver::SolverOptions& options)
      : chain_(chain), mc_(mc), options_(options), stuck_(moment_stuck(mc)), pred_(static_cast<std::size_t>(mc.size())) {
    for (int i = 0; i < mc.size(); ++i)
      for_edges(i, [&](int j, const Scalar&) { pred_[static_cast<std::size_t>(j)].push_back(i); });
  }

  PropertyValue check(const Property& p) {
    const PathFormula& f = p.path;
    PropertyValue out;
    std::optional<Scalar> value;
    if (p.op == Property::Operator::Rounds) {
      value = expected_rounds(sat(f.right), out.by_graph);
      out.infinite = !value;
    } else {
      std::vector<char> left = f.kind == PathFormula::Kind::Until ? sat(f.left) : all(1);
      std::vector<char> right = sat(f.right);
      if (f.kind == PathFormula::Kind::Globally) {
        // G phi = !(true U !phi): its probability is one minus that of reaching !phi.
        for (auto& r : right) r = !r;
      }
      value = f.rounds ? bounded_until(left, right, *f.rounds) : until(left, right, out.by_graph);
      if (f.kind == PathFormula::Kind::Globally) value = Scalar(1) - *value;
      if (p.condition) value = conditional(*value, right, sat(*p.condition), p, out.by_graph);
    }
    if (value) out.value = number(*value);
    if (p.cmp) out.verdict = verdict(p, out);
    return out;
  }

  double residual = 0.0;
  std::string solver_name;

private:
  // P(F phi | F psi) = P(F phi and F psi) / P(F psi), where the joint probability is
  // P(F phi) + P(F psi) - P(F (phi | psi)): on a path, "phi at some moment or psi at some moment" is
  // "phi | psi at some moment". With rationals exact; in doubles the subtraction may lose digits
  // when the joint probability is much smaller than P(F phi), and the value is clamped to [0, 1].
  Scalar conditional(const Scalar& p_phi, const std::vector<char>& phi, const std::vector<char>& psi, const Property& p, bool& by_graph) {
    bool graph_psi = false, graph_or = false;
    const Scalar p_psi = until(all(1), psi, graph_psi);
    if (!is_positive(p_psi))
      throw AnalysisError(to_string(p) + ": the condition has probability 0 (P=? [ F " + to_string(*p.condition) +
                          " ] = 0), so the conditional probability is undefined");
    std::vector<char> either(phi.size());
    for (std::size_t i = 0; i < phi.size(); ++i) either[i] = phi[i] || psi[i];
    const Scalar p_or = until(all(1), either, graph_or);
    Scalar joint = p_phi + p_psi - p_or;
    if (joint < Scalar(0)) joint = Scalar(0);
    Scalar v = joint / p_psi;
    if (v > Scalar(1)) v = Scalar(1);
    by_graph = by_graph && graph_psi && graph_or;
    return v;
  }

  template <class Visit>
  void for_edges(int i, Visit visit) const {
    for (std::int64_t k = mc_.next.begin[static_cast<std::size_t>(i)]; k < mc_.next.begin[static_cast<std::size_t>(i) + 1]; ++k)
      visit(mc_.next.index[static_cast<std::size_t>(k)], mc_.next.value[static_cast<std::size_t>(k)]);
  }
  std::vector<char> all(char v) const { return std::vector<char>(static_cast<std::size_t>(mc_.size()), v); }

  // The moments where a state formula holds (docs/exact-analysis.md, "Labels").
  std::vector<char> sat(const StateFormula& f) const {
    using K = StateFormula::Kind;
    using MK = typename MomentChain<Scalar>::Kind;
    const int n = mc_.size();
    std::vector<char> out(static_cast<std::size_t>(n), 0);
    auto each = [&](auto holds) {
      for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = holds(i) ? 1 : 0;
    };
    switch (f.kind) {
      case K::True: each([](int) { return true; }); break;
      case K::False: break;
      case K::Success: each([&](int i) { return mc_.kind[static_cast<std::size_t>(i)] == MK::Success; }); break;
      case K::Failure: each([&](int i) { return mc_.kind[static_cast<std::size_t>(i)] == MK::Failure; }); break;
      case K::Stuck: out = stuck_; break;
      case K::Init: out[static_cast<std::size_t>(mc_.initial)] = 1; break;
      case K::TaskState: each([&](int i) { return mc_.task[static_cast<std::size_t>(i)] == f.id; }); break;
      case K::Count:
        if (!chain_.representative.empty())
          throw AnalysisError("internal error: a property counts robots on a lumped chain; please report this");
        if (f.id < 0 || f.id >= chain_.istates) throw AnalysisError("internal error: n(" + f.name + ") is not bound; please report this");
        each([&](int i) {
          return compare(static_cast<long long>(robots_in(chain_, mc_.round[static_cast<std::size_t>(i)], f.id)), f.cmp, f.count);
        });
        break;
      case K::Sent: {
        const auto& tracked = chain_.tracked_messages;
        auto it = std::find(tracked.begin(), tracked.end(), f.id);
        if (it == tracked.end() || mc_.sent.size() != static_cast<std::size_t>(n))
          throw AnalysisError("internal error: sent(" + f.name + ") on a chain that does not record it; please report this");
        const std::uint32_t bit = 1u << (it - tracked.begin());
        each([&](int i) { return (mc_.sent[static_cast<std::size_t>(i)] & bit) != 0; });
        break;
      }
      case K::Not:
        out = sat(f.args[0]);
        for (auto& v : out) v = !v;
        break;
      case K::And:
        out = sat(f.args[0]);
        for (std::size_t a = 1; a < f.args.size(); ++a) {
          std::vector<char> b = sat(f.args[a]);
          for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(i)] && b[static_cast<std::size_t>(i)];
        }
        break;
      case K::Or:
        for (const auto& arg : f.args) {
          std::vector<char> b = sat(arg);
          for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(i)] || b[static_cast<std::size_t>(i)];
        }
        break;
      case K::Implies: {
        std::vector<char> a = sat(f.args[0]), b = sat(f.args[1]);
        for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = !a[static_cast<std::size_t>(i)] || b[static_cast<std::size_t>(i)];
        break;
      }
    }
    return out;
  }

  // Every node from which some node of `from` is reachable through nodes of `through` (plus `from`).
  std::vector<char> backward(const std::vector<char>& from, const std::vector<char>& through) const {
    std::vector<char> seen = from;
    std::deque<int> work;
    for (int i = 0; i < mc_.size(); ++i)
      if (seen[static_cast<std::size_t>(i)]) work.push_back(i);
    while (!work.empty()) {
      int j = work.front();
      work.pop_front();
      for (int i : pred_[static_cast<std::size_t>(j)])
        if (!seen[static_cast<std::size_t>(i)] && through[static_cast<std::size_t>(i)]) seen[static_cast<std::size_t>(i)] = 1, work.push_back(i);
    }
    return seen;
  }

  // The nodes of `within` reachable from the initial node inside `within`, in a block numbering.
  std::vector<int> reachable_block(const std::vector<char>& within, std::vector<int>& block_of) const {
    std::vector<int> nodes;
    block_of.assign(static_cast<std::size_t>(mc_.size()), -1);
    if (!within[static_cast<std::size_t>(mc_.initial)]) return nodes;
    block_of[static_cast<std::size_t>(mc_.initial)] = 0;
    nodes.push_back(mc_.initial);
    for (std::size_t k = 0; k < nodes.size(); ++k)
      for_edges(nodes[k], [&](int j, const Scalar&) {
        if (within[static_cast<std::size_t>(j)] && block_of[static_cast<std::size_t>(j)] < 0) {
          block_of[static_cast<std::size_t>(j)] = static_cast<int>(nodes.size());
          nodes.push_back(j);
        }
      });
    return nodes;
  }

  // x = Q x + b over the block, with exit from the edges that leave it; returns x at the initial node.
  Scalar solve_block(const std::vector<int>& nodes, const std::vector<int>& block_of, const std::vector<Scalar>& b, const std::string& what) {
    CsrMatrix<Scalar> Q;
    Q.n = static_cast<int>(nodes.size());
    Q.row_begin.push_back(0);
    std::vector<Scalar> exit;
    for (int i : nodes) {
      Scalar leave(0);
      for_edges(i, [&](int j, const Scalar& p) {
        if (block_of[static_cast<std::size_t>(j)] >= 0) {
          Q.col.push_back(block_of[static_cast<std::size_t>(j)]);
          Q.val.push_back(p);
        } else {
          leave += p;
        }
      });
      Q.row_begin.push_back(static_cast<std::int64_t>(Q.col.size()));
      exit.push_back(leave);
    }
    Columns<Scalar> B{b}, X;
    auto r = solve(Q, exit, B, X, options_, solver_name);
    require_ok(r, solver_name, what);
    residual = std::max(residual, r.residual);
    return X[0][0];
  }

  // P(left U right) from the initial moment: Prob0 and Prob1 by graph search, a solve for the rest.
  Scalar until(const std::vector<char>& left, const std::vector<char>& right, bool& by_graph) {
    const int n = mc_.size();
    std::vector<char> on_way(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) on_way[static_cast<std::size_t>(i)] = left[static_cast<std::size_t>(i)] && !right[static_cast<std::size_t>(i)];
    std::vector<char> some = backward(right, on_way);  // P > 0
    std::vector<char> none(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) none[static_cast<std::size_t>(i)] = !some[static_cast<std::size_t>(i)];
    std::vector<char> doubtful = backward(none, on_way);  // P < 1
    std::vector<char> maybe(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) maybe[static_cast<std::size_t>(i)] = some[static_cast<std::size_t>(i)] && doubtful[static_cast<std::size_t>(i)];
    const auto s0 = static_cast<std::size_t>(mc_.initial);
    if (!maybe[s0]) {
      by_graph = true;
      return Scalar(some[s0] ? 1 : 0);
    }
    std::vector<int> block_of;
    std::vector<int> nodes = reachable_block(maybe, block_of);
    std::vector<Scalar> b;
    for (int i : nodes) {
      Scalar sure(0);  // one step into a node where the path formula holds with probability 1
      for_edges(i, [&](int j, const Scalar& p) {
        if (some[static_cast<std::size_t>(j)] && !doubtful[static_cast<std::size_t>(j)]) sure += p;
      });
      b.push_back(sure);
    }
    return solve_block(nodes, block_of, b, "(I - Q) x = b for an until probability");
  }

  // P(left U<=K right): the probability mass moved forward round by round. A round start's edges
  // take one round (docs: a moment of round k has time k, the start of round k+1 has time k); the
  // moments inside a round follow their parents in node order, so one pass per round suffices.
  Scalar bounded_until(const std::vector<char>& left, const std::vector<char>& right, long long K) {
    const auto s0 = static_cast<std::size_t>(mc_.initial);
    if (right[s0]) return Scalar(1);
    if (!left[s0]) return Scalar(0);
    const int n = mc_.size();
    std::vector<int> starts, inner;  // round starts; the moments inside rounds, parents before children
    for (int i = 0; i < n; ++i) (mc_.starts_round(i) ? starts : inner).push_back(i);
    std::vector<Scalar> mass(static_cast<std::size_t>(n), Scalar(0)), next(static_cast<std::size_t>(n), Scalar(0));
    mass[s0] = Scalar(1);
    Scalar hit(0);
    for (long long k = 0; k < K; ++k) {
      bool alive = false;
      auto push = [&](int j, const Scalar& q) {
        const auto u = static_cast<std::size_t>(j);
        if (right[u]) hit += q;
        else if (!left[u] || mc_.ended(j)) return;  // the path formula fails here (an end repeats for ever)
        else if (mc_.starts_round(j)) next[u] += q, alive = true;
        else mass[u] += q;  // a moment later in this round
      };
      for (int i : starts) {
        if (!is_positive(mass[static_cast<std::size_t>(i)])) continue;
        const Scalar m = mass[static_cast<std::size_t>(i)];
        mass[static_cast<std::size_t>(i)] = Scalar(0);
        for_edges(i, [&](int j, const Scalar& p) { push(j, Scalar(m * p)); });
      }
      for (int i : inner) {
        if (!is_positive(mass[static_cast<std::size_t>(i)])) continue;
        const Scalar m = mass[static_cast<std::size_t>(i)];
        mass[static_cast<std::size_t>(i)] = Scalar(0);
        for_edges(i, [&](int j, const Scalar& p) { push(j, Scalar(m * p)); });
      }
      std::swap(mass, next);
      if (!alive) break;  // nothing left that could still satisfy it: later rounds add exactly 0
    }
    return hit;
  }

  // R{"rounds"}=? [ F target ]: the expected number of round starts before the first target moment,
  // infinite (nullopt) unless the target is reached with probability 1, as in PRISM.
  std::optional<Scalar> expected_rounds(const std::vector<char>& target, bool& by_graph) {
    const int n = mc_.size();
    const auto s0 = static_cast<std::size_t>(mc_.initial);
    if (target[s0]) {
      by_graph = true;
      return Scalar(0);
    }
    std::vector<char> other(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) other[static_cast<std::size_t>(i)] = !target[static_cast<std::size_t>(i)];
    std::vector<char> some = backward(target, other);
    std::vector<char> none(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) none[static_cast<std::size_t>(i)] = !some[static_cast<std::size_t>(i)];
    if (backward(none, other)[s0]) return std::nullopt;  // P(F target) < 1
    std::vector<int> block_of;
    std::vector<int> nodes = reachable_block(other, block_of);
    std::vector<Scalar> b;
    for (int i : nodes) b.push_back(Scalar(mc_.starts_round(i) ? 1 : 0));  // one round per round start
    return solve_block(nodes, block_of, b, "(I - Q) x = r for the expected rounds");
  }

  bool verdict(const Property& p, const PropertyValue& v) const {
    if (v.infinite) return *p.cmp == Comparison::Greater || *p.cmp == Comparison::GreaterEqual || *p.cmp == Comparison::NotEqual;
    if (v.value.exact) return compare(*v.value.exact, *p.cmp, p.bound);
    if (v.by_graph) return compare(mpq_class(v.value.value), *p.cmp, p.bound);
    const double b = p.bound.get_d();
    if (std::fabs(v.value.value - b) <= kVerdictMargin) {
      std::ostringstream o;
      o.precision(17);
      o << to_string(p) << ": the value " << v.value.value << " is within " << kVerdictMargin << " of the bound " << p.bound_text
        << ", closer than double precision can decide; use --solver rational for an exact verdict";
      throw AnalysisError(o.str());
    }
    return compare(mpq_class(v.value.value), *p.cmp, p.bound);
  }

  const AbsorbingChain<Scalar>& chain_;
  const MomentChain<Scalar>& mc_;
  solver::SolverOptions options_;
  std::vector<char> stuck_;
  std::vector<std::vector<int>> pred_;
};

template <class Scalar>
QueryResult run(const Model& model, const std::vector<Property>& properties, const QueryOptions& options) {
  QueryResult out;
  BuildOptions b = options.build;
  b.track_rules = true;  // the chain records the task states each round passes through
  for (const auto& p : properties) {
    if (p.uses_counts()) out.per_istate = b.lump, b.lump = false;  // n(m) needs every internal state's own count
    for (MessageId c : p.messages_sent())  // sent(c): the chain records whether each round sent c
      if (std::find(b.track_sent.begin(), b.track_sent.end(), c) == b.track_sent.end()) b.track_sent.push_back(c);
  }
  // The floating-point underflow flag over the build and the checks, as analyze's (Analysis.cpp).
  if constexpr (std::is_same_v<Scalar, double>) std::feclearexcept(FE_UNDERFLOW);
  AbsorbingChain<Scalar> chain = build_chain<Scalar>(model, b);
  auto t0 = std::chrono::steady_clock::now();
  MomentChain<Scalar> mc = build_moment_chain(chain);
  out.states = chain.size();
  out.moments = mc.size();
  out.lumped = !chain.representative.empty();
  out.build_seconds = chain.build_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto t1 = std::chrono::steady_clock::now();
  Checker<Scalar> checker(chain, mc, options.solver);
  for (const auto& p : properties) out.values.push_back(checker.check(p));
  out.solver = std::is_same_v<Scalar, mpq_class> ? "rational" : std::string(solver::to_string(options.solver.kind));
  out.residual = checker.residual;
  out.exact = std::is_same_v<Scalar, mpq_class>;
  if constexpr (std::is_same_v<Scalar, double>) {
    // A probability the file states below the normal range became 0 or lost digits when it was read,
    // before the flag was cleared: it is found from its exact value.
    out.tiny_probability = first_tiny_probability(model);
    out.underflow = std::fetestexcept(FE_UNDERFLOW) != 0 || out.tiny_probability.has_value();
  }
  out.check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return out;
}

}  // namespace

template <class Scalar>
PropertyValue check_property(const AbsorbingChain<Scalar>& chain, const MomentChain<Scalar>& moments, const Property& property,
                             const solver::SolverOptions& options, double& residual) {
  Checker<Scalar> c(chain, moments, options);
  PropertyValue v = c.check(property);
  residual = std::max(residual, c.residual);
  return v;
}

QueryResult query(const Model& model, const std::vector<Property>& properties, const QueryOptions& options) {
  if (!model.controller) throw InputError(SourceLoc{model.file, 0, 0}, "the model has no controller to check properties of");
  if (options.solver.kind == solver::SolverKind::Rational) {
    require_exact_distributions(model);
    return run<mpq_class>(model, properties, options);
  }
  return run<double>(model, properties, options);
}

template PropertyValue check_property<double>(const AbsorbingChain<double>&, const MomentChain<double>&, const Property&,
                                              const solver::SolverOptions&, double&);
template PropertyValue check_property<mpq_class>(const AbsorbingChain<mpq_class>&, const MomentChain<mpq_class>&, const Property&,
                                                 const solver::SolverOptions&, double&);

}  // namespace mrsc
