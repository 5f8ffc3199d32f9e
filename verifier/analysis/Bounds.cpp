// The interval chain's IMC bounds and the branch and bound over a parameter box (Bounds.hpp), and the
// two problems it is run on: named parameters (expressions) and rule probabilities.
#include "mrsc/verifier/analysis/Bounds.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/verifier/solver/ImcReach.hpp"
#include "mrsc/verifier/solver/ImcReward.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace mrsc {
namespace {

// The interval chain as an interval Markov chain with the goal `success` (else failure); the other
// absorbing state is the rest.
solver::IntervalChain imc_of(const AbsorbingChain<Interval>& c, bool success) {
  solver::IntervalChain m;
  m.n = c.size();
  m.begin = c.transitions.begin;
  m.to.assign(c.transitions.index.begin(), c.transitions.index.end());
  m.lo.reserve(c.transitions.value.size());
  m.hi.reserve(c.transitions.value.size());
  for (const Interval& x : c.transitions.value) {
    m.lo.push_back(x.lo);
    m.hi.push_back(x.hi);
  }
  for (int i = 0; i < m.n; ++i) {
    const Interval& s = c.to_success[static_cast<std::size_t>(i)];
    const Interval& f = c.to_failure[static_cast<std::size_t>(i)];
    const Interval& g = success ? s : f;
    const Interval& r = success ? f : s;
    m.goal_lo.push_back(g.lo);
    m.goal_hi.push_back(g.hi);
    m.rest_lo.push_back(r.lo);
    m.rest_hi.push_back(r.hi);
  }
  return m;
}

struct Leaf {
  ParameterBox box;
  ChainBounds bounds;
};

// A sub-box's bounds hold on it, and so do its parent's: keep the tighter of each.
ChainBounds intersect(ChainBounds a, const ChainBounds& parent) {
  auto meet = [](auto& x, const auto& y) {
    x.low = std::max(x.low, y.low);
    x.high = std::min(x.high, y.high);
  };
  meet(a.success, parent.success);
  meet(a.failure, parent.failure);
  meet(a.rounds, parent.rounds);
  return a;
}

// The relative gap between an extreme found and its bound (Bounds.hpp, BoxBoundsResult).
double rounds_gap(double found, double bound) {
  if (found == bound) return 0.0;  // both infinite, too
  if (std::isinf(found) || std::isinf(bound)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::fabs(found - bound)) / std::max(1.0, std::fabs(found));
}

BoxValue value_of(const AnalysisResult& a) {
  return BoxValue{a.p_success.value, a.p_failure.value,
                  a.expected_rounds ? a.expected_rounds->value : std::numeric_limits<double>::infinity()};
}

std::vector<double> centre(const ParameterBox& b) {
  std::vector<double> c(b.low.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = 0.5 * (b.low[k] + b.high[k]);
  return c;
}

}  // namespace

ChainBounds interval_chain_bounds(const Model& model, const ParameterBox& box, BuildOptions build) {
  BoxScope scope(&box);
  const AbsorbingChain<Interval> chain = build_chain<Interval>(model, build);
  ChainBounds out;
  out.states = chain.size();
  for (bool success : {true, false}) {
    const solver::ImcBounds b = solver::imc_reach_bounds(imc_of(chain, success));
    ProbabilityBounds& p = success ? out.success : out.failure;
    p.low = b.low[static_cast<std::size_t>(chain.initial)];
    p.high = b.high[static_cast<std::size_t>(chain.initial)];
    out.converged = out.converged && b.converged;
  }
  const solver::ImcRoundsBounds r = solver::imc_rounds_bounds(imc_of(chain, true));
  out.rounds.low = r.low[static_cast<std::size_t>(chain.initial)];
  out.rounds.high = r.high[static_cast<std::size_t>(chain.initial)];
  out.converged = out.converged && r.converged;
  return out;
}

BoxProblem rule_box_problem(const Model& model, const std::vector<RuleRef>& rules, const AnalysisOptions& options) {
  const Controller& c = *model.controller;
  auto rp = std::make_shared<RuleParameters>();
  rp->istate.assign(c.istate.size(), -1);
  rp->comm.assign(c.comm.size(), -1);
  rp->act.assign(c.act.size(), -1);
  rp->count = static_cast<int>(rules.size());
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const RuleRef& r = rules[k];
    std::vector<int>& list = r.kind == RuleRef::Kind::Act ? rp->act : r.kind == RuleRef::Kind::IState ? rp->istate : rp->comm;
    if (r.index < 0 || static_cast<std::size_t>(r.index) >= list.size()) throw InputError("a bound parameter names a rule that does not exist");
    list[static_cast<std::size_t>(r.index)] = static_cast<int>(k);
  }
  auto copy = std::make_shared<Model>(model);
  BoxProblem p;
  p.exact = [copy, rules, options](const std::vector<double>& point) {
    Controller& cc = *copy->controller;
    for (std::size_t k = 0; k < rules.size(); ++k) {
      const RuleRef& r = rules[k];
      const Probability v{mpq_class(point[k])};
      if (r.kind == RuleRef::Kind::Act) cc.act[static_cast<std::size_t>(r.index)].p = v;
      else if (r.kind == RuleRef::Kind::IState) cc.istate[static_cast<std::size_t>(r.index)].p = v;
      else cc.comm[static_cast<std::size_t>(r.index)].p = v;
    }
    return value_of(analyze(*copy, options));
  };
  p.enclose = [copy, rp, options](const ParameterBox& box) {
    BuildOptions build = options.build;
    build.parameters = rp.get();
    return interval_chain_bounds(*copy, box, build);
  };
  return p;
}

BoxProblem named_box_problem(const Model& model, const std::vector<int>& parameters, const AnalysisOptions& options) {
  if (model.population && uses_parameters(model))
    throw InputError("bounds over a parameter box: the population world turns its probabilities into numbers before the "
                     "chain sees them, so parameters there are not supported yet");
  auto copy = std::make_shared<Model>(model);
  const std::vector<mpq_class> base = current_point(model);
  auto move_to = [copy, base, parameters](const std::vector<double>& point) {
    std::vector<mpq_class> p = base;
    for (std::size_t k = 0; k < parameters.size(); ++k) p[static_cast<std::size_t>(parameters[k])] = mpq_class(point[k]);
    set_parameter_values(*copy, p);
  };
  BoxProblem out;
  out.exact = [copy, move_to, options](const std::vector<double>& point) {
    move_to(point);
    return value_of(analyze(*copy, options));
  };
  out.enclose = [copy, move_to, base, parameters, options](const ParameterBox& b) {
    // The task-graph world leaves out probabilities that are 0 at the model's current point: built at
    // the box's centre, the chain's structure is right for the whole box only when no expression is 0
    // there without being 0 over the whole box. (The population world, which also treats 1 specially,
    // is refused above.)
    std::vector<double> mid(parameters.size());
    for (std::size_t k = 0; k < mid.size(); ++k) mid[k] = 0.5 * (b.low[k] + b.high[k]);
    move_to(mid);
    ParameterBox box = b;
    for (const mpq_class& v : current_point(*copy)) {
      const Interval x = enclose(v);
      box.named.push_back(ParamInterval{x.lo, x.hi});
    }
    for (std::size_t k = 0; k < parameters.size(); ++k) box.named[static_cast<std::size_t>(parameters[k])] = ParamInterval{b.low[k], b.high[k]};
    bool structure_holds = true;
    for_each_probability(*copy, [&](const Probability& p) {
      if (!p.expression() || !structure_holds) return;
      ParamInterval r{0.0, 1.0};
      try {
        r = p.expression()->range(box.named);
      } catch (const std::domain_error&) {
        structure_holds = false;  // a divisor may be 0 somewhere in this box
        return;
      }
      if (p.is_zero() && !(r.low == 0 && r.high == 0)) structure_holds = false;
    });
    if (!structure_holds) return ChainBounds{};  // [0, 1] both: sound, and the halves are tried again
    BuildOptions build = options.build;
    build.parameters = nullptr;
    return interval_chain_bounds(*copy, box, build);
  };
  return out;
}

BoxBoundsResult bound_over_box(const BoxProblem& problem, const ParameterBox& box, const BoxBoundsOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t dims = box.low.size();
  BoxBoundsResult out;
  bool any = false;
  auto evaluate = [&](const std::vector<double>& point) {
    const BoxValue v = problem.exact(point);
    ++out.evaluations;
    const BoxPoint p{point, v.p_success, v.p_failure, v.expected_rounds};
    if (!any || v.p_success < out.worst.p_success) out.worst = p;
    if (!any || v.p_success > out.best.p_success) out.best = p;
    if (!any || v.expected_rounds < out.rounds_lowest.expected_rounds) out.rounds_lowest = p;
    if (!any || v.expected_rounds > out.rounds_highest.expected_rounds) out.rounds_highest = p;
    any = true;
  };
  // The corners (at most 2^4 of them) and the centre.
  if (dims <= 4)
    for (std::uint32_t mask = 0; mask < (1u << dims); ++mask) {
      std::vector<double> p(dims);
      for (std::size_t k = 0; k < dims; ++k) p[k] = (mask >> k & 1u) ? box.high[k] : box.low[k];
      evaluate(p);
    }
  evaluate(centre(box));

  std::vector<Leaf> leaves{Leaf{box, problem.enclose(box)}};
  auto update = [&] {
    out.success = {1.0, 0.0};
    out.failure = {1.0, 0.0};
    out.rounds = {std::numeric_limits<double>::infinity(), 0.0};
    out.converged = true;
    for (const Leaf& l : leaves) {
      out.success.low = std::min(out.success.low, l.bounds.success.low);
      out.success.high = std::max(out.success.high, l.bounds.success.high);
      out.failure.low = std::min(out.failure.low, l.bounds.failure.low);
      out.failure.high = std::max(out.failure.high, l.bounds.failure.high);
      out.rounds.low = std::min(out.rounds.low, l.bounds.rounds.low);
      out.rounds.high = std::max(out.rounds.high, l.bounds.rounds.high);
      out.converged = out.converged && l.bounds.converged;
    }
    out.gap_low = std::max(0.0, out.worst.p_success - out.success.low);
    out.gap_high = std::max(0.0, out.success.high - out.best.p_success);
    out.rounds_gap_low = rounds_gap(out.rounds_lowest.expected_rounds, out.rounds.low);
    out.rounds_gap_high = rounds_gap(out.rounds_highest.expected_rounds, out.rounds.high);
  };
  // Ties (boxes with trivial bounds, say) go to the larger box.
  auto size = [&](const ParameterBox& b) {
    double v = 1.0;
    for (std::size_t k = 0; k < dims; ++k)
      if (box.high[k] > box.low[k]) v *= (b.high[k] - b.low[k]) / (box.high[k] - box.low[k]);
    return v;
  };
  // Splits the leaf whose `key` is largest in two along its widest dimension (relative to the whole
  // box), bounds and evaluates the halves; false when it cannot be split further.
  auto split = [&](auto key) {
    std::size_t pick = 0;
    for (std::size_t i = 1; i < leaves.size(); ++i) {
      const double a = key(leaves[i].bounds), b = key(leaves[pick].bounds);
      if (a > b || (a == b && size(leaves[i].box) > size(leaves[pick].box))) pick = i;
    }
    const ParameterBox b = leaves[pick].box;
    const ChainBounds parent = leaves[pick].bounds;
    std::size_t dim = 0;
    double widest = -1.0;
    for (std::size_t k = 0; k < dims; ++k) {
      const double whole = box.high[k] - box.low[k];
      const double w = whole > 0.0 ? (b.high[k] - b.low[k]) / whole : 0.0;
      if (w > widest) {
        widest = w;
        dim = k;
      }
    }
    const double mid = 0.5 * (b.low[dim] + b.high[dim]);
    if (!(widest > 0.0) || !(mid > b.low[dim] && mid < b.high[dim])) return false;
    ParameterBox lower = b, upper = b;
    lower.high[dim] = mid;
    upper.low[dim] = mid;
    leaves[pick] = Leaf{lower, intersect(problem.enclose(lower), parent)};
    leaves.push_back(Leaf{upper, intersect(problem.enclose(upper), parent)});
    evaluate(centre(lower));
    evaluate(centre(upper));
    update();
    return true;
  };
  auto stopped = [&] { return (options.stop && options.stop->stop_requested()) || static_cast<int>(leaves.size()) >= options.max_boxes; };
  update();
  // First pass: P(success), the side with the larger gap each time.
  while (!(out.gap_low <= options.gap && out.gap_high <= options.gap) && !stopped()) {
    const bool low_side = out.gap_low >= out.gap_high;
    if (!split([&](const ChainBounds& c) { return low_side ? -c.success.low : c.success.high; })) break;
  }
  // Second pass: E[rounds], to its gap relative to the value.
  const std::size_t first = leaves.size();
  while (!(out.rounds_gap_low <= options.rounds_gap && out.rounds_gap_high <= options.rounds_gap) && !stopped() &&
         static_cast<int>(leaves.size() - first) < options.max_rounds_boxes) {
    const bool low_side = out.rounds_gap_low >= out.rounds_gap_high;
    if (!split([&](const ChainBounds& c) { return low_side ? -c.rounds.low : c.rounds.high; })) break;
  }
  out.reached = out.gap_low <= options.gap && out.gap_high <= options.gap;  // the second pass only narrows
  out.rounds_boxes = static_cast<int>(leaves.size() - first);
  out.rounds_reached = out.rounds_gap_low <= options.rounds_gap && out.rounds_gap_high <= options.rounds_gap;
  out.boxes = static_cast<int>(leaves.size());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mrsc
