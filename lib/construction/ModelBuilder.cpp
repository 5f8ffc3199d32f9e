// Builds the mrsc model of a construction layout (lib/construction/ModelBuilder.hpp), Section 5.1.2.
// Everything is exact (GMP rationals), so every distribution sums to exactly 1 for the rational solver.
#include "mrsc/construction/ModelBuilder.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace mrsc::construction {
namespace {

// The probability that a robot at this site reads it as `as`: right, or misread as the twin kind.
mpq_class read_as(const Site& site, const Observation& as, const Noise& noise) {
  const mpq_class& miss = site.observation.kind == SiteKind::Flush ? noise.flush_as_corner : noise.corner_as_flush;
  if (site.observation == as) return 1 - miss;
  if (site.observation.misread() == as) return miss;
  return 0;
}

// The model's named parameters (docs/construction.md, "Parameters"), in this order.
const std::vector<std::string>& parameter_order() {
  static const std::vector<std::string> names{"misread_flush", "misread_corner", "place_flush", "place_corner", "perceive"};
  return names;
}

// The parameter name of a site kind's misread probability and of a placement's success.
const char* miss_name(SiteKind k) { return k == SiteKind::Flush ? "misread_flush" : "misread_corner"; }
const char* success_name(PlacementKind k) { return k == PlacementKind::Corner ? "place_corner" : "place_flush"; }

// A sum of symbolic terms with integer counts: "2 * (1 - misread_flush) + misread_corner".
using TermCounts = std::map<std::string, long>;

std::string sum_text(const TermCounts& terms) {
  std::string out;
  for (const auto& [term, count] : terms) {
    if (count == 0) continue;
    if (!out.empty()) out += " + ";
    out += count == 1 ? term : std::to_string(count) + " * " + term;
  }
  return out.empty() ? "0" : out;
}

// A sum as a factor of a product: in parentheses when it has more than one term.
std::string factor(const std::string& sum) { return sum.find(" + ") == std::string::npos ? sum : "(" + sum + ")"; }

// The probability `value` as the expression `text`, checked: the expression must give the value the
// exact construction computed at the nominal point (a bug in the text would change every number).
Probability as_expression(const std::string& text, const mpq_class& value, const std::vector<mpq_class>& point) {
  std::string why;
  auto e = Expression::parse(text, parameter_order(), &why);
  if (!e) throw std::logic_error("construction: bad generated expression '" + text + "': " + why);
  if (e->evaluate(point) != value) throw std::logic_error("construction: expression '" + text + "' differs from " + value.get_str());
  if (e->is_constant()) return Probability(value);  // a plain number, written as one
  return Probability::from_expression(std::make_shared<const Expression>(std::move(*e)), value);
}

struct OutcomeKey {
  Outcome::Kind kind;
  StateId target;
  friend auto operator<=>(const OutcomeKey&, const OutcomeKey&) = default;
};

// The layout's states by configuration, looked up as "this grid plus one brick" without building
// the new grid: Zobrist hashing (the XOR of one fixed random word per brick), checked cell by cell
// on a hit.
class ConfigIndex {
public:
  void add(const Grid& g, StateId id) {
    by_hash_.emplace(hash(g), std::make_pair(&g, id));
  }
  // The state whose configuration is g with a brick of `colour` added at c, if any.
  std::optional<StateId> find_with(const Grid& g, std::uint64_t g_hash, Cell c, Colour colour) const {
    if (!g.inside(c) || g.brick(c)) return std::nullopt;
    auto [lo, hi] = by_hash_.equal_range(g_hash ^ word(g, c, colour));
    for (auto it = lo; it != hi; ++it) {
      const Grid& h = *it->second.first;
      if (h.rows() != g.rows() || h.cols() != g.cols() || h.at(c) != colour) continue;
      bool same = true;
      for (int r = 0; r < g.rows() && same; ++r)
        for (int k = 0; k < g.cols() && same; ++k)
          if (Cell{r, k} != c && h.at({r, k}) != g.at({r, k})) same = false;
      if (same) return it->second.second;
    }
    return std::nullopt;
  }
  static std::uint64_t hash(const Grid& g) {
    std::uint64_t h = 0;
    for (int r = 0; r < g.rows(); ++r)
      for (int k = 0; k < g.cols(); ++k)
        if (auto c = g.at({r, k})) h ^= word(g, {r, k}, *c);
    return h;
  }

private:
  static std::uint64_t word(const Grid& g, Cell c, Colour colour) {
    // splitmix64 of (cell, colour): fixed, well mixed.
    std::uint64_t x = (static_cast<std::uint64_t>(c.row * g.cols() + c.col) * kColourCount +
                       static_cast<std::uint64_t>(colour)) + 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  }
  std::unordered_multimap<std::uint64_t, std::pair<const Grid*, StateId>> by_hash_;
};

// The sites of one state by their true observation, so that an action looks only at the sites
// that can be perceived as its trigger.
using SiteIndex = std::map<Observation, std::vector<const Site*>>;

SiteIndex index_sites(const std::vector<Site>& ss) {
  SiteIndex out;
  for (const auto& s : ss) out[s.observation].push_back(&s);
  return out;
}

// P(s, a, .) for a robot that has decided to do `a` because it perceived a's trigger in state s:
// it is at one of the sites it could have perceived as the trigger (the true ones and those of the
// other kind with the same colours), in proportion to how likely each reads so; a correct read
// places the brick (success -> the resulting configuration), a misread follows the misread policy.
// Returns no outcomes when no site can be perceived as the trigger.
std::vector<Outcome> action_outcomes(const Grid& grid, std::uint64_t grid_hash, const SiteIndex& index,
                                     const Placement& a, const Noise& noise, const ConfigIndex& states,
                                     const std::vector<mpq_class>& point) {
  const Observation trigger = a.trigger();
  std::vector<const Site*> candidates;
  for (const Observation& x : {trigger, trigger.misread()})
    if (auto it = index.find(x); it != index.end()) candidates.insert(candidates.end(), it->second.begin(), it->second.end());
  mpq_class total = 0;
  for (const Site* s : candidates) total += read_as(*s, trigger, noise);
  if (total == 0) return {};
  const mpq_class& success = a.kind == PlacementKind::Corner ? noise.corner_success : noise.flush_success;
  std::map<OutcomeKey, mpq_class> sum;
  // The same sums as text: the weight of a site is "(1 - misread_K)" when it truly is the trigger and
  // "misread_K" when it is the twin; the outcome is numerator / total.
  const std::string S = success_name(a.kind);
  auto weight_text = [&](const Site& s) {
    const std::string m = miss_name(s.observation.kind);
    return s.observation == trigger ? "(1 - " + m + ")" : m;
  };
  TermCounts total_terms;
  std::map<OutcomeKey, TermCounts> numerator;
  for (const Site* s : candidates)
    if (read_as(*s, trigger, noise) != 0) ++total_terms[weight_text(*s)];
  // One kind of weight only: every share is count / n, a number (no division by a parameter).
  const bool uniform = total_terms.size() == 1;
  for (const Site* s : candidates) {
    const mpq_class w = read_as(*s, trigger, noise);
    if (w == 0) continue;
    const mpq_class share = w / total;
    const std::string wt = uniform ? std::string() : weight_text(*s) + " * ";
    if (auto cell = placement_cell(*s, a)) {
      OutcomeKey placed{Outcome::Kind::Fail, -1};
      if (auto t = states.find_with(grid, grid_hash, *cell, a.brick)) placed = {Outcome::Kind::Task, *t};
      sum[placed] += share * success;
      sum[{Outcome::Kind::Fail, -1}] += share * (1 - success);
      ++numerator[placed][wt + S];
      ++numerator[{Outcome::Kind::Fail, -1}][wt + "(1 - " + S + ")"];
    } else {
      const OutcomeKey misread{noise.misread == MisreadPolicy::Fail ? Outcome::Kind::Fail : Outcome::Kind::Stay, -1};
      sum[misread] += share;
      ++numerator[misread][uniform ? std::string("1") : weight_text(*s)];
    }
  }
  long n_sites = 0;
  for (const auto& [t, c] : total_terms) n_sites += c;
  const std::string denominator = uniform ? std::to_string(n_sites) : "(" + sum_text(total_terms) + ")";
  std::vector<Outcome> out;
  for (const auto& [k, p] : sum) {
    if (p == 0) continue;
    Outcome o;
    o.kind = k.kind;
    o.target = k.target;
    const std::string num = sum_text(numerator[k]);
    o.p = as_expression(denominator == "1" ? num : factor(num) + " / " + denominator, p, point);
    out.push_back(o);
  }
  return out;
}

// Every placement that fits an observation: any colour; LEFT and RIGHT on a FLUSH, CORNER on a CORNER.
std::vector<Placement> placements_on(const Observation& x) {
  std::vector<Placement> out;
  for (int c = 0; c < kColourCount; ++c) {
    const auto brick = static_cast<Colour>(c);
    if (x.kind == SiteKind::Flush) {
      out.push_back({brick, PlacementKind::RightFlush, x.right, x.left});
      out.push_back({brick, PlacementKind::LeftFlush, x.right, x.left});
    } else {
      out.push_back({brick, PlacementKind::Corner, x.right, x.left});
    }
  }
  return out;
}

}  // namespace

Noise effective_noise(const Layout& layout, const BuildOptions& options) {
  return options.noise_off ? layout.noise.switched_off() : layout.noise;
}

std::vector<ObservationShare> observation_distribution(const std::vector<Site>& ss, const Noise& noise) {
  std::map<Observation, mpq_class> sum;
  if (ss.empty()) return {};
  // Perceive, then be at a uniformly random site, then read it (rightly or as the twin kind).
  const mpq_class per_site = noise.perceive / static_cast<long>(ss.size());
  for (const auto& s : ss) {
    const mpq_class& miss = s.observation.kind == SiteKind::Flush ? noise.flush_as_corner : noise.corner_as_flush;
    sum[s.observation] += per_site * (1 - miss);
    sum[s.observation.misread()] += per_site * miss;
  }
  // By name, as --show lists the sites.
  std::map<std::string, ObservationShare> by_name;
  for (const auto& [x, p] : sum)
    if (p != 0) by_name.emplace(x.name(), ObservationShare{x, p});
  std::vector<ObservationShare> out;
  for (auto& [name, share] : by_name) out.push_back(std::move(share));
  return out;
}

Model build_model(const Layout& layout, const BuildOptions& options) {
  check_layout(layout);
  const Noise noise = effective_noise(layout, options);
  Model m;
  m.name = layout.name;
  m.robots = layout.robots;
  m.robots_loc = layout.robots_loc;
  World& w = m.world;

  // The noise as named parameters (docs/construction.md): every probability below is an expression
  // over them, so --param misread_flush=... moves the whole model.
  const mpq_class values[] = {noise.flush_as_corner, noise.corner_as_flush, noise.flush_success, noise.corner_success, noise.perceive};
  std::vector<mpq_class> point;
  for (std::size_t i = 0; i < parameter_order().size(); ++i) {
    Parameter p;
    p.name = parameter_order()[i];
    p.nominal = p.value = values[i];
    p.loc = layout.noise_loc;
    m.parameters.push_back(p);
    point.push_back(values[i]);
  }

  // States: the non-terminal ones in file order, then the terminals in `terminal` order, as the
  // model file lists them (world.states, then task.terminal).
  std::vector<StateId> id_of(layout.states.size(), -1);
  for (std::size_t i = 0; i < layout.states.size(); ++i)
    if (!layout.is_terminal(static_cast<int>(i))) id_of[i] = w.states.intern(layout.states[i].name);
  for (int t : layout.terminals)
    id_of[static_cast<std::size_t>(t)] = w.states.intern(layout.states[static_cast<std::size_t>(t)].name);
  const int n = w.states.size();
  w.state_loc.assign(static_cast<std::size_t>(n), SourceLoc{});
  ConfigIndex configs;
  for (std::size_t i = 0; i < layout.states.size(); ++i) {
    w.state_loc[static_cast<std::size_t>(id_of[i])] = layout.states[i].loc;
    configs.add(layout.states[i].grid, id_of[i]);
  }

  std::vector<const Grid*> grid_of(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < layout.states.size(); ++i) grid_of[static_cast<std::size_t>(id_of[i])] = &layout.states[i].grid;

  m.task.start = id_of[static_cast<std::size_t>(layout.start)];
  for (int t : layout.terminals) m.task.terminals.push_back(id_of[static_cast<std::size_t>(t)]);
  std::set<std::pair<StateId, StateId>> edge_seen;
  for (const auto& e : layout.edges) {
    const StateId u = id_of[static_cast<std::size_t>(e.from)], v = id_of[static_cast<std::size_t>(e.to)];
    if (edge_seen.insert({u, v}).second) m.task.edges.push_back({u, v, e.loc});
  }
  m.task.finalize(n);

  // O(s, x) for the non-terminal states.
  w.O.by_state.assign(static_cast<std::size_t>(n), {});
  for (StateId s = 0; s < n; ++s) {
    if (m.task.is_terminal(s)) continue;
    const std::vector<Site> ss = sites(*grid_of[static_cast<std::size_t>(s)]);
    // O(s, x) = perceive * (sum over the sites of x of (1 - misread) + over its twins of misread) / n.
    std::map<Observation, TermCounts> terms;
    for (const auto& site : ss) {
      ++terms[site.observation]["(1 - " + std::string(miss_name(site.observation.kind)) + ")"];
      ++terms[site.observation.misread()][miss_name(site.observation.kind)];
    }
    for (const auto& share : observation_distribution(ss, noise)) {
      ObservationWeight ow;
      ow.obs = w.observations.intern(share.observation.name());
      ow.p = as_expression("perceive * " + factor(sum_text(terms[share.observation])) + " / " + std::to_string(ss.size()), share.p, point);
      w.O.by_state[static_cast<std::size_t>(s)].push_back(ow);
    }
  }

  // The actions: those the edges name, in edge order, then (--all-actions) every placement on an
  // observation some non-terminal state can give, in name order.
  std::vector<Placement> actions;
  std::set<Placement> have;
  for (const auto& e : layout.edges)
    if (have.insert(e.action).second) actions.push_back(e.action);
  if (options.all_actions) {
    std::map<std::string, Placement> extra;
    for (StateId s = 0; s < n; ++s) {
      if (m.task.is_terminal(s)) continue;
      for (const auto& ow : w.O.of(s))
        for (const auto& p : placements_on(*Observation::parse(w.observations.name(ow.obs))))
          if (!have.count(p)) extra.emplace(p.name(), p);
    }
    for (const auto& [name, p] : extra) {
      have.insert(p);
      actions.push_back(p);
    }
  }
  w.action_specs.resize(actions.size());
  for (const auto& a : actions) {
    const ActionId id = w.actions.intern(a.name());
    w.action_specs[static_cast<std::size_t>(id)].trigger = w.observations.intern(a.trigger().name());
  }
  for (const auto& e : layout.edges) {
    auto& spec = w.action_specs[static_cast<std::size_t>(*w.actions.find(e.action.name()))];
    if (!spec.loc.known()) spec.loc = e.action_loc;
  }

  // P(s, a, .) for every action whose trigger s can show.
  w.P.unlisted = UnlistedPolicy::Stay;
  w.P.by_state.assign(static_cast<std::size_t>(n), {});
  for (StateId s = 0; s < n; ++s) {
    if (m.task.is_terminal(s)) continue;
    const Grid& grid = *grid_of[static_cast<std::size_t>(s)];
    const std::vector<Site> ss = sites(grid);
    const SiteIndex index = index_sites(ss);
    const std::uint64_t grid_hash = ConfigIndex::hash(grid);
    for (const auto& a : actions) {
      auto outcomes = action_outcomes(grid, grid_hash, index, a, noise, configs, point);
      if (outcomes.empty()) continue;
      ActionEffect effect;
      effect.action = *w.actions.find(a.name());
      effect.outcomes = std::move(outcomes);
      w.P.by_state[static_cast<std::size_t>(s)].push_back(std::move(effect));
    }
  }
  return m;
}

}  // namespace mrsc::construction
