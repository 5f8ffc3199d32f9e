// Parameter checks (see ParameterValidate.hpp). A probability is proved to stay in [0, 1] by interval
// evaluation with bisection; a distribution's sum is proved identically 1 by exact evaluation on a grid
// that determines a polynomial of its degree. Where no proof is found, exact points are searched for a
// counterexample, and the message names it.
#include "mrsc/parse/ParameterValidate.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"
#include "mrsc/model/Parameters.hpp"
#include "mrsc/parse/ModelValidate.hpp"
#include "mrsc/parse/ModelWriter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

namespace mrsc {
namespace {

constexpr int kMaxBoxes = 256;          // bisection budget per probability
constexpr std::size_t kMaxGrid = 4096;  // exact points per search
constexpr int kRandomPoints = 256;      // exact random points where no grid determines the function

const mpq_class& tolerance() {
  static const mpq_class tol(1, 1000000000);  // 1e-9, the model format's sum tolerance
  return tol;
}

// A probability of the model with the place and the name messages give it.
struct Site {
  const Probability* p;
  SourceLoc loc;
  std::string what;
};

// A distribution: its parts sum to exactly 1 (outcomes) or to at most 1 (observations, misreadings).
struct Distribution {
  std::vector<const Probability*> parts;
  SourceLoc loc;
  std::string what;
  bool at_most_one;
};

std::string outcome_name(const Model& m, const Outcome& o) {
  if (o.kind == Outcome::Kind::Fail) return "fail";
  if (o.kind == Outcome::Kind::Stay) return "stay";
  return m.state_name(o.target);
}

std::vector<Site> sites(const Model& m) {
  std::vector<Site> out;
  for (StateId s = 0; s < m.state_count() && !m.population; ++s) {
    if (m.task.is_terminal(s)) continue;
    for (const auto& w : m.world.O.of(s)) out.push_back({&w.p, w.loc, "O(" + m.state_name(s) + ", " + m.obs_name(w.obs) + ")"});
    for (const auto& e : m.world.P.by_state[static_cast<std::size_t>(s)])
      for (const auto& o : e.outcomes)
        out.push_back({&o.p, o.loc, "P(" + m.state_name(s) + ", " + m.action_name(e.action) + ", " + outcome_name(m, o) + ")"});
  }
  if (m.controller) {
    int i = 0;
    for (const auto& r : m.controller->istate) out.push_back({&r.p, r.loc, "IState rule " + std::to_string(++i) + " (" + rule_text(m, r) + ")"});
    i = 0;
    for (const auto& r : m.controller->comm) out.push_back({&r.p, r.loc, "Comm rule " + std::to_string(++i) + " (" + rule_text(m, r) + ")"});
    i = 0;
    for (const auto& r : m.controller->act) out.push_back({&r.p, r.loc, "Act rule " + std::to_string(++i) + " (" + rule_text(m, r) + ")"});
  }
  if (m.population) {
    const Population& pop = *m.population;
    for (std::size_t r = 0; r < pop.misperceive.size(); ++r)
      for (std::size_t r2 = 0; r2 < pop.misperceive[r].size(); ++r2)
        out.push_back({&pop.misperceive[r][r2], pop.misperceive_loc,
                       "the probability of reading " + pop.roles.name(static_cast<int>(r)) + " as " + pop.roles.name(static_cast<int>(r2))});
    for (std::size_t a = 0; a < pop.switches.size(); ++a)
      if (pop.switches[a]) out.push_back({&pop.switches[a]->p, pop.switches[a]->loc, "world.actions." + m.action_name(static_cast<int>(a)) + ".p"});
  }
  return out;
}

std::vector<Distribution> distributions(const Model& m) {
  std::vector<Distribution> out;
  for (StateId s = 0; s < m.state_count() && !m.population; ++s) {
    if (m.task.is_terminal(s)) continue;
    Distribution obs{{}, m.world.state_loc[static_cast<std::size_t>(s)], "the observation probabilities of state '" + m.state_name(s) + "'", true};
    for (const auto& w : m.world.O.of(s)) obs.parts.push_back(&w.p);
    out.push_back(std::move(obs));
    for (const auto& e : m.world.P.by_state[static_cast<std::size_t>(s)]) {
      Distribution d{{}, e.loc, "the outcome probabilities of action " + m.action_name(e.action) + " in state '" + m.state_name(s) + "'", false};
      for (const auto& o : e.outcomes) d.parts.push_back(&o.p);
      out.push_back(std::move(d));
    }
  }
  if (m.population)
    for (std::size_t r = 0; r < m.population->misperceive.size(); ++r) {
      Distribution d{{}, m.population->misperceive_loc, "world.misperceive." + m.population->roles.name(static_cast<int>(r)), true};
      for (const auto& p : m.population->misperceive[r]) d.parts.push_back(&p);
      out.push_back(std::move(d));
    }
  return out;
}

bool ranged(const Parameter& p) { return p.low && p.high && *p.low < *p.high; }

// The ranged parameters a set of expressions depends on, sorted.
std::vector<int> varying(const Model& m, const std::vector<const Expression*>& exprs) {
  std::vector<int> out;
  for (const Expression* e : exprs)
    for (int id : e->parameters_used())
      if (ranged(m.parameters[static_cast<std::size_t>(id)])) out.push_back(id);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// A box of exact parameter intervals; the parameters that do not vary are points.
struct Box {
  std::vector<mpq_class> low, high;
};

Box declared_box(const Model& m) {
  Box b;
  for (const auto& p : m.parameters) {
    b.low.push_back(ranged(p) ? *p.low : p.value);
    b.high.push_back(ranged(p) ? *p.high : p.value);
  }
  return b;
}

// Halves box b along its widest varying parameter (ids) and pushes both halves onto work: the
// bisection step of both proofs below.
void bisect_widest(const Box& b, const std::vector<int>& ids, std::vector<Box>& work) {
  std::size_t widest = static_cast<std::size_t>(ids.front());
  for (int id : ids) {
    const auto i = static_cast<std::size_t>(id);
    if (b.high[i] - b.low[i] > b.high[widest] - b.low[widest]) widest = i;
  }
  Box left = b, right = b;
  left.high[widest] = right.low[widest] = (b.low[widest] + b.high[widest]) / 2;
  work.push_back(std::move(left));
  work.push_back(std::move(right));
}

double round_down(const mpq_class& q) {
  const double d = q.get_d();  // truncates toward zero
  return mpq_class(d) <= q ? d : std::nextafter(d, -std::numeric_limits<double>::infinity());
}
double round_up(const mpq_class& q) {
  const double d = q.get_d();
  return mpq_class(d) >= q ? d : std::nextafter(d, std::numeric_limits<double>::infinity());
}

std::vector<ParamInterval> doubles(const Box& b) {
  std::vector<ParamInterval> out;
  for (std::size_t i = 0; i < b.low.size(); ++i) out.push_back({round_down(b.low[i]), round_up(b.high[i])});
  return out;
}

std::vector<mpq_class> center(const Box& b) {
  std::vector<mpq_class> out;
  for (std::size_t i = 0; i < b.low.size(); ++i) out.push_back((b.low[i] + b.high[i]) / 2);
  return out;
}

// The points of a tensor grid: `steps[k]` + 1 equally spaced values of parameter ids[k] over the box
// (steps 0: the low end), the other parameters at the box's low end (= their value when not ranged).
// Calls f(point) until it returns false; returns false when stopped.
template <class F>
bool for_each_grid_point(const Box& box, const std::vector<int>& ids, const std::vector<int>& steps, F f) {
  std::vector<int> k(ids.size(), 0);
  std::vector<mpq_class> point = box.low;
  for (;;) {
    for (std::size_t j = 0; j < ids.size(); ++j) {
      const auto i = static_cast<std::size_t>(ids[j]);
      point[i] = steps[j] == 0 ? box.low[i] : box.low[i] + (box.high[i] - box.low[i]) * k[j] / steps[j];
    }
    if (!f(point)) return false;
    std::size_t j = 0;
    while (j < ids.size() && ++k[j] > steps[j]) k[j++] = 0;
    if (j == ids.size()) return true;
  }
}

std::size_t grid_size(const std::vector<int>& steps) {
  std::size_t n = 1;
  for (int s : steps) {
    n *= static_cast<std::size_t>(s) + 1;
    if (n > kMaxGrid) return kMaxGrid + 1;
  }
  return n;
}
// The same for `dims` parameters of `per` steps each.
// (No temporary vector: GCC 12 warned a false -Wfree-nonheap-object on one inlined here.)
std::size_t grid_size(std::size_t dims, int per) {
  std::size_t n = 1;
  for (std::size_t i = 0; i < dims; ++i) {
    n *= static_cast<std::size_t>(per) + 1;
    if (n > kMaxGrid) return kMaxGrid + 1;
  }
  return n;
}

// Exact random points of the box (a fixed seed: the same model gives the same message every time).
template <class F>
bool for_each_random_point(const Box& box, const std::vector<int>& ids, int count, F f) {
  std::mt19937_64 rng(20051);
  std::uniform_int_distribution<long> u(0, 1 << 20);
  std::vector<mpq_class> point = box.low;
  for (int n = 0; n < count; ++n) {
    for (int id : ids) {
      const auto i = static_cast<std::size_t>(id);
      point[i] = box.low[i] + (box.high[i] - box.low[i]) * mpq_class(u(rng), 1 << 20);
    }
    if (!f(point)) return false;
  }
  return true;
}

// ---- every probability in [0, 1] over the range --------------------------------------------------

enum class Proof { Proved, Violated, Unknown };

// Interval evaluation on the box, bisected (widest varying parameter first) within kMaxBoxes boxes;
// the center of every box that is not proved is evaluated exactly, for a counterexample.
Proof prove_unit(const Expression& e, const Box& whole, const std::vector<int>& ids, std::vector<mpq_class>* witness) {
  std::vector<Box> work{whole};
  int boxes = 0;
  bool unknown = false;
  while (!work.empty()) {
    Box b = std::move(work.back());
    work.pop_back();
    ++boxes;
    bool proved = false;
    try {
      const ParamInterval r = e.range(doubles(b));
      proved = r.low >= 0 && r.high <= 1;
    } catch (const std::domain_error&) {
      // a divisor's interval contains 0 here: split further
    }
    if (proved) continue;
    const auto c = center(b);
    try {
      const mpq_class v = e.evaluate(c);
      if (sgn(v) < 0 || v > 1) {
        *witness = c;
        return Proof::Violated;
      }
    } catch (const std::domain_error&) {
      *witness = c;
      return Proof::Violated;
    }
    if (boxes + static_cast<int>(work.size()) >= kMaxBoxes) {
      unknown = true;
      continue;
    }
    bisect_widest(b, ids, work);
  }
  return unknown ? Proof::Unknown : Proof::Proved;
}

// Vertices and a grid of 9 values per varying parameter (within kMaxGrid points), exactly.
bool search_unit_violation(const Expression& e, const Box& box, const std::vector<int>& ids, std::vector<mpq_class>* witness) {
  int per = 8;
  while (per > 1 && grid_size(ids.size(), per) > kMaxGrid) --per;
  bool found = false;
  auto test = [&](const std::vector<mpq_class>& x) {
    try {
      const mpq_class v = e.evaluate(x);
      found = sgn(v) < 0 || v > 1;
    } catch (const std::domain_error&) {
      found = true;
    }
    if (found) *witness = x;
    return !found;
  };
  for_each_grid_point(box, ids, std::vector<int>(ids.size(), per), test);
  if (!found) for_each_random_point(box, ids, kRandomPoints, test);
  return found;
}

std::string value_at(const Expression& e, const std::vector<mpq_class>& x) {
  try {
    return exact_text(e.evaluate(x));
  } catch (const std::domain_error&) {
    return "undefined (division by zero)";
  }
}

void check_unit_over_range(const Model& m, const Site& s, const Box& box, std::vector<Diagnostic>& warnings) {
  const Expression* e = s.p->expression();
  if (!e) return;
  const auto ids = varying(m, {e});
  if (ids.empty()) return;  // checked at the point
  std::vector<mpq_class> witness;
  Proof proof = prove_unit(*e, box, ids, &witness);
  if (proof == Proof::Unknown && search_unit_violation(*e, box, ids, &witness)) proof = Proof::Violated;
  if (proof == Proof::Violated)
    throw InputError(s.loc, s.what + " = " + value_at(*e, witness) + " at " + point_text(m, witness, ids) + ", outside [0, 1] (it is written '" +
                                e->text() + "'; the parameters range over their declared range)");
  if (proof == Proof::Unknown)
    warnings.push_back({Diagnostic::Severity::Warning, s.loc,
                        s.what + " = '" + e->text() + "' could not be proved to stay in [0, 1] over the declared parameter ranges (no point outside was found either)"});
}

// ---- every distribution sums right over the range ------------------------------------------------

std::optional<mpq_class> sum_at(const std::vector<const Probability*>& parts, const std::vector<mpq_class>& x) {
  mpq_class sum = 0;
  try {
    for (const Probability* p : parts) sum += p->expression() ? p->expression()->evaluate(x) : p->exact();
  } catch (const std::domain_error&) {
    return std::nullopt;
  }
  return sum;
}

// Outcomes: the sum is 1 at every point. When every part is a polynomial, the sum minus 1 is a
// polynomial of degree <= d_i in parameter i, and one that vanishes on a tensor grid of d_i + 1 values
// per parameter vanishes everywhere: the grid proves the identity. With division, or when the grid is
// too big, exact random points are tested instead (a test, not a proof).
// Observations: the sum is at most 1. The same grid shows when the sum is a constant (then the point
// check suffices); otherwise interval bounds with bisection, then a search for a counterexample.
void check_sum_over_range(const Model& m, const Distribution& d, const Box& box, std::vector<Diagnostic>& warnings) {
  std::vector<const Expression*> exprs;
  for (const Probability* p : d.parts)
    if (p->expression()) exprs.push_back(p->expression());
  const auto ids = varying(m, exprs);
  if (ids.empty()) return;
  std::vector<int> steps;
  bool polynomial = true;
  for (int id : ids) {
    int deg = 0;
    for (const Expression* e : exprs) {
      auto dg = e->degree(id);
      if (!dg) polynomial = false;
      else deg = std::max(deg, *dg);
    }
    steps.push_back(std::max(deg, 1));
  }
  const bool grid_proves = polynomial && grid_size(steps) <= kMaxGrid;

  std::optional<mpq_class> first;
  bool constant = true;
  std::vector<mpq_class> witness;
  mpq_class worst = 0;
  auto visit = [&](const std::vector<mpq_class>& x) {
    const auto s = sum_at(d.parts, x);
    if (!s) {
      witness = x;
      throw InputError(d.loc, d.what + " are undefined (division by zero) at " + point_text(m, x, ids));
    }
    if (!first) first = *s;
    if (*s != *first) constant = false;
    const mpq_class excess = d.at_most_one ? mpq_class(*s - 1) : mpq_class(abs(*s - 1));
    if (excess > tolerance() && excess > worst) {
      worst = excess;
      witness = x;
    }
    return true;
  };
  if (grid_proves) for_each_grid_point(box, ids, steps, visit);
  else for_each_random_point(box, ids, kRandomPoints, visit);
  if (!witness.empty()) {
    const mpq_class s = *sum_at(d.parts, witness);
    throw InputError(d.loc, d.what + " sum to " + exact_text(s) + " at " + point_text(m, witness, ids) + ", " +
                                (d.at_most_one ? "more than 1" : "expected 1 over the declared parameter ranges"));
  }
  if (!d.at_most_one || (grid_proves && constant)) {
    if (!grid_proves)
      warnings.push_back({Diagnostic::Severity::Warning, d.loc,
                          d.what + " sum to 1 at " + std::to_string(kRandomPoints) +
                              " exact random points of the declared parameter ranges, but that is a test, not a proof (the probabilities divide by a parameter, or use too many)"});
    return;
  }
  // At most one, not constant: bound the sum of the parts' intervals, bisecting the box.
  std::vector<Box> work{box};
  int boxes = 0;
  while (!work.empty()) {
    Box b = std::move(work.back());
    work.pop_back();
    double high = 0;
    bool ok = true;
    try {
      const auto db = doubles(b);
      for (const Probability* p : d.parts) {
        const double h = p->expression() ? p->expression()->range(db).high : round_up(p->exact());
        high = std::nextafter(high + h, std::numeric_limits<double>::infinity());
      }
      ok = high <= 1 + 1e-9;
    } catch (const std::domain_error&) {
      ok = false;
    }
    if (ok) continue;
    if (++boxes >= kMaxBoxes) {
      warnings.push_back({Diagnostic::Severity::Warning, d.loc,
                          d.what + " could not be proved to sum to at most 1 over the declared parameter ranges (no point above was found either)"});
      return;
    }
    bisect_widest(b, ids, work);
  }
}

}  // namespace

std::string point_text(const Model& m, const std::vector<mpq_class>& point, const std::vector<int>& ids) {
  std::string out;
  for (int id : ids) out += (out.empty() ? "" : ", ") + m.parameters[static_cast<std::size_t>(id)].name + "=" + exact_text(point[static_cast<std::size_t>(id)]);
  return out;
}

std::optional<ProbabilitySite> probability_site(const Model& m, const Probability* p) {
  for (const Site& s : sites(m))
    if (s.p == p) return ProbabilitySite{s.loc, s.what};
  return std::nullopt;
}

void check_probabilities_at_point(const Model& m) {
  const auto x = current_point(m);
  for (const Site& s : sites(m)) {
    const mpq_class& v = s.p->exact();
    if (sgn(v) >= 0 && v <= 1) continue;
    const Expression* e = s.p->expression();
    std::string where;
    if (e) where = " (written '" + e->text() + "') at " + point_text(m, x, e->parameters_used());
    throw InputError(s.loc, s.what + " = " + exact_text(v) + where + ", outside [0, 1]");
  }
}

void validate_parameter_ranges(const Model& m, std::vector<Diagnostic>& warnings) {
  if (m.parameters.empty()) return;
  const Box box = declared_box(m);
  for (const Site& s : sites(m)) check_unit_over_range(m, s, box, warnings);
  for (const Distribution& d : distributions(m)) check_sum_over_range(m, d, box, warnings);
  // A declared parameter that no probability uses changes nothing; say so, it may be a typo.
  std::vector<char> used(m.parameters.size(), 0);
  for_each_probability(m, [&](const Probability& p) {
    if (p.expression())
      for (int id : p.expression()->parameters_used()) used[static_cast<std::size_t>(id)] = 1;
  });
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i])
      warnings.push_back({Diagnostic::Severity::Warning, m.parameters[i].loc, "parameter '" + m.parameters[i].name + "' is declared but no probability uses it"});
}

void apply_parameter_settings(Model& m, const std::vector<ParameterSetting>& settings) {
  if (settings.empty()) return;
  auto point = current_point(m);
  std::vector<int> set;
  for (const auto& s : settings) {
    auto id = find_parameter(m, s.name);
    if (!id) {
      std::string names;
      for (const auto& p : m.parameters) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("--param " + s.name + ": the model declares no parameter '" + s.name + "' (" +
                       (names.empty() ? std::string("it declares no parameters") : "declared: " + names) + ")");
    }
    const Parameter& p = m.parameters[static_cast<std::size_t>(*id)];
    // The last of two values would silently win: a typo in a script, most likely.
    if (std::find(set.begin(), set.end(), *id) != set.end())
      throw InputError(p.loc, "--param " + s.name + " is given twice (" + s.name + "=" + exact_text(point[static_cast<std::size_t>(*id)]) +
                                  " and " + s.name + "=" + exact_text(s.value) + "); give each parameter one value");
    if ((p.low && s.value < *p.low) || (p.high && s.value > *p.high))
      throw InputError(p.loc, "--param " + s.name + "=" + exact_text(s.value) + " lies outside the range [" + exact_text(*p.low) + ", " +
                                  exact_text(*p.high) + "] the model declares for it");
    point[static_cast<std::size_t>(*id)] = s.value;
    set.push_back(*id);
  }
  set_parameter_values(m, point);
  try {
    check_probabilities_at_point(m);
    std::vector<Diagnostic> ignored;  // the warnings were given when the model was read
    validate_model(m, ignored);
  } catch (const InputError& e) {
    throw blamed_on_settings(e, settings);
  }
}

InputError blamed_on_settings(const InputError& e, const std::vector<ParameterSetting>& settings) {
  std::string set;
  for (const auto& s : settings) set += (set.empty() ? "" : ", ") + s.name + "=" + exact_text(s.value);
  return InputError(e.loc(), e.message() + " (with --param " + set + ")");
}

}  // namespace mrsc
