// O and P of a population world (docs/semantics.md, "Population worlds"): the view is a uniform
// sample without replacement (multivariate hypergeometric), misperception a per-robot confusion,
// the observation the first predicate that holds; a switch applied is judged against the targets.
#include "mrsc/world/PopulationWorld.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/world/Compositions.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mrsc {
namespace {

std::string percent(const mpq_class& share) {
  mpq_class p = share * 100;
  p.canonicalize();
  return exact_text(p) + "%";
}

std::string allocation_text(const Model& m, const std::vector<mpq_class>& share) {
  std::string out;
  for (std::size_t r = 0; r < share.size(); ++r)
    if (sgn(share[r]) != 0) out += (out.empty() ? "" : ", ") + m.population->roles.name(static_cast<int>(r)) + ": " + percent(share[r]);
  return "{" + out + "}";
}

// k of n as an exact share; canonical, so that comparisons with the file's constants are exact.
mpq_class share_of(std::uint32_t k, std::uint32_t n) {
  mpq_class q(k, n);
  q.canonicalize();
  return q;
}

mpz_class binom(unsigned long n, unsigned long k) {
  mpz_class r;
  mpz_bin_uiui(r.get_mpz_t(), n, k);
  return r;
}

double binom_d(std::uint32_t n, std::uint32_t k) {
  if (k > n) return 0.0;
  if (k > n - k) k = n - k;
  double r = 1.0;
  for (std::uint32_t i = 1; i <= k; ++i) r = r * static_cast<double>(n - k + i) / static_cast<double>(i);
  return r;
}

}  // namespace

PopulationWorld::PopulationWorld(const Model& model)
    : model_(model), spec_(*model.population), roles_(static_cast<std::size_t>(model.population->roles.size())),
      robots_(static_cast<std::uint32_t>(model.robots)) {
  const Population& p = spec_;
  const std::uint32_t N = robots_;
  if (static_cast<std::uint32_t>(p.view_others) > N - 1)
    throw InputError(p.view_loc, "world.view.others is " + std::to_string(p.view_others) + ", but with " + std::to_string(N) +
                                     " robots a robot has only " + std::to_string(N - 1) + " others to see");
  const int S = model.state_count();
  lo_.assign(static_cast<std::size_t>(S), {});
  hi_ = lo_;
  nominal_ = lo_;
  for (StateId s = 0; s < S; ++s) {
    const Allocation& t = p.targets.at(static_cast<std::size_t>(s));
    if (t.counts_for && *t.counts_for != model.robots)
      throw InputError(t.loc, "the allocation of task state '" + model.state_name(s) + "' is written as counts for " +
                                  std::to_string(*t.counts_for) + " robots, but the model runs " + std::to_string(N) +
                                  " (write shares such as 70% to vary N)");
    auto& lo = lo_[static_cast<std::size_t>(s)];
    auto& hi = hi_[static_cast<std::size_t>(s)];
    std::uint64_t sum_lo = 0, sum_hi = 0;
    for (std::size_t r = 0; r < roles_; ++r) {
      mpq_class a = (t.share[r] - p.tolerance) * N, b = (t.share[r] + p.tolerance) * N;
      mpz_class l, h;
      mpz_cdiv_q(l.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());
      mpz_fdiv_q(h.get_mpz_t(), b.get_num_mpz_t(), b.get_den_mpz_t());
      if (l < 0) l = 0;
      if (h > N) h = N;
      lo.push_back(l <= h ? static_cast<std::uint32_t>(l.get_ui()) : 1u);
      hi.push_back(l <= h ? static_cast<std::uint32_t>(h.get_ui()) : 0u);
      if (l > h) {
        mpq_class robots = t.share[r] * N;
        robots.canonicalize();
        throw InputError(t.loc, "task state '" + model.state_name(s) + "' asks " + percent(t.share[r]) + " of the robots to forage " +
                                    p.roles.name(static_cast<int>(r)) + ", which is " + exact_text(robots) + " of " + std::to_string(N) +
                                    " robots: not a whole number within task.tolerance " + percent(p.tolerance) +
                                    " (choose N so that every share is whole robots, or give a tolerance)");
      }
      sum_lo += lo.back();
      sum_hi += hi.back();
    }
    if (sum_lo > N || sum_hi < N)
      throw InputError(t.loc, "the allocation " + allocation_text(model, t.share) + " of task state '" + model.state_name(s) +
                                  "' cannot be met by exactly " + std::to_string(N) + " robots within task.tolerance " + percent(p.tolerance));
    // The point that stands for the target: from the lower corner, add robots where the target
    // wants them most until there are N.
    auto& n = nominal_[static_cast<std::size_t>(s)];
    n = lo;
    for (std::uint64_t k = sum_lo; k < N; ++k) {
      std::size_t best = roles_;
      mpq_class best_gap;
      for (std::size_t r = 0; r < roles_; ++r) {
        if (n[r] >= hi[r]) continue;
        mpq_class gap = t.share[r] * N - n[r];
        if (best == roles_ || gap > best_gap) best = r, best_gap = gap;
      }
      ++n[best];
    }
  }
  // Children of one state must not share an allocation: which one the task moved to would be
  // undefined (docs/semantics.md).
  for (StateId s = 0; s < S; ++s) {
    const auto& kids = model.task.children[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i < kids.size(); ++i)
      for (std::size_t j = i + 1; j < kids.size(); ++j) {
        const auto a = static_cast<std::size_t>(kids[i]), b = static_cast<std::size_t>(kids[j]);
        std::uint64_t lo = 0, hi = 0;
        bool meet = true;
        for (std::size_t r = 0; r < roles_; ++r) {
          const std::uint32_t l = std::max(lo_[a][r], lo_[b][r]), h = std::min(hi_[a][r], hi_[b][r]);
          if (l > h) meet = false;
          lo += l;
          hi += h;
        }
        if (meet && lo <= N && N <= hi)
          throw InputError(p.targets[b].loc, "task states '" + model.state_name(kids[i]) + "' and '" + model.state_name(kids[j]) +
                                                 "', both children of '" + model.state_name(s) +
                                                 "', share an allocation: the task could not tell which one was reached");
      }
  }
  // The initial allocation: the file's, or the start state's target.
  if (p.initial) {
    if (p.initial->counts_for && *p.initial->counts_for != model.robots)
      throw InputError(p.initial->loc, "world.initial is written as counts for " + std::to_string(*p.initial->counts_for) + " robots, but the model runs " +
                                           std::to_string(N) + " (write shares such as 100% to vary N)");
    initial_.assign(roles_, 0);
    std::uint64_t sum = 0;
    for (std::size_t r = 0; r < roles_; ++r) {
      mpq_class c = p.initial->share[r] * N;
      c.canonicalize();
      if (c.get_den() != 1)
        throw InputError(p.initial->loc, "world.initial asks " + percent(p.initial->share[r]) + " of " + std::to_string(N) + " robots to forage " +
                                             p.roles.name(static_cast<int>(r)) + ": not a whole number of robots");
      initial_[r] = static_cast<std::uint32_t>(c.get_num().get_ui());
      sum += initial_[r];
    }
    (void)sum;
    if (!in_target(model.task.start, initial_.data()))
      throw InputError(p.initial->loc, "world.initial is not the allocation of the start state '" + model.state_name(model.task.start) +
                                           "' (the task starts there, so the robots must too)");
  } else {
    initial_ = nominal_[static_cast<std::size_t>(model.task.start)];
  }
  for (const auto& pred : p.observations) {
    if (std::find(observations_.begin(), observations_.end(), pred.obs) == observations_.end()) observations_.push_back(pred.obs);
    Predicate q{pred.obs, pred.self, {}};
    for (const auto& c : pred.conditions) {
      // Shares in the file are small fractions; a constant whose terms do not fit is refused.
      if (!c.value.get_num().fits_slong_p() || !c.value.get_den().fits_slong_p() || abs(c.value.get_num()) > (1L << 40) ||
          c.value.get_den() > (1L << 40))
        throw InputError(c.loc, "the share " + exact_text(c.value) + " has a numerator or denominator too large for mrsc (at most 2^40)");
      q.conditions.push_back({c.role, c.op, c.value.get_num().get_si(), c.value.get_den().get_si()});
    }
    predicates_.push_back(std::move(q));
  }
  for (std::size_t a = 0; a < p.switches.size(); ++a)
    if (p.switches[a]) switch_actions_.push_back(static_cast<ActionId>(a));

  // Tables for the Monte Carlo engine's observe(double): a dense index of the views (the last role's
  // count follows from the others'), when it stays small.
  const auto k = static_cast<std::uint32_t>(p.view_others);
  double dense = 1.0;
  for (std::size_t i = 1; i < roles_; ++i) dense *= k + 1.0;
  if (p.misperceive.empty() && dense * static_cast<double>(roles_) <= 4e6 && static_cast<double>(N + 1) * (k + 1) <= 4e6) {
    view_stride_ = static_cast<std::size_t>(dense);
    view_obs_.assign(view_stride_ * roles_, -1);
    for_each_composition(std::vector<std::uint32_t>(roles_, k), k, [&](const std::vector<std::uint32_t>& v) {
      std::size_t index = 0, scale = 1;
      for (std::size_t r = 0; r + 1 < roles_; ++r, scale *= k + 1) index += v[r] * scale;
      for (std::size_t own = 0; own < roles_; ++own) view_obs_[own * view_stride_ + index] = observation_of_reading(static_cast<RoleId>(own), v);
    });
    binomial_.assign(static_cast<std::size_t>(N + 1) * (k + 1), 0.0);
    for (std::uint32_t n = 0; n <= N; ++n)
      for (std::uint32_t j = 0; j <= k && j <= n; ++j) binomial_[static_cast<std::size_t>(n) * (k + 1) + j] = binom_d(n, j);
  }
}

void PopulationWorld::observe_fast(const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const {
  const auto k = static_cast<std::uint32_t>(spec_.view_others);
  std::vector<std::uint32_t> others(roles, roles + roles_);
  --others[static_cast<std::size_t>(own)];
  std::vector<double> by_obs(static_cast<std::size_t>(model_.world.observations.size()), 0.0);
  const std::int32_t* table = view_obs_.data() + static_cast<std::size_t>(own) * view_stride_;
  const double views = binomial_[static_cast<std::size_t>(robots_ - 1) * (k + 1) + k];
  for_each_composition(others, k, [&](const std::vector<std::uint32_t>& v) {
    std::size_t index = 0, scale = 1;
    double w = 1.0;
    for (std::size_t r = 0; r < roles_; ++r) {
      if (r + 1 < roles_) index += v[r] * scale, scale *= k + 1;
      w *= binomial_[static_cast<std::size_t>(others[r]) * (k + 1) + v[r]];
    }
    const int x = table[index];
    if (x >= 0) by_obs[static_cast<std::size_t>(x)] += w / views;
  });
  out.clear();
  for (ObsId x : observations_)
    if (by_obs[static_cast<std::size_t>(x)] > 0.0) out.push_back({x, by_obs[static_cast<std::size_t>(x)]});
}

const std::string& PopulationWorld::role_name(RoleId r) const { return spec_.roles.name(r); }

const std::vector<ObsId>& PopulationWorld::possible_observations(StateId) const { return observations_; }

RoleId PopulationWorld::switch_role(ActionId a) const {
  if (a < 0 || static_cast<std::size_t>(a) >= spec_.switches.size() || !spec_.switches[static_cast<std::size_t>(a)]) return -1;
  return spec_.switches[static_cast<std::size_t>(a)]->role;
}

bool PopulationWorld::in_target(StateId s, const std::uint32_t* roles) const {
  const auto& lo = lo_[static_cast<std::size_t>(s)];
  const auto& hi = hi_[static_cast<std::size_t>(s)];
  for (std::size_t r = 0; r < roles_; ++r)
    if (roles[r] < lo[r] || roles[r] > hi[r]) return false;
  return true;
}

int PopulationWorld::observation_of(RoleId own, const std::vector<std::uint32_t>& perceived, std::uint32_t seen) const {
  using Op = ShareCondition::Op;
  for (const auto& pred : predicates_) {
    if (!pred.self.empty() && std::find(pred.self.begin(), pred.self.end(), own) == pred.self.end()) continue;
    bool holds = true;
    for (const auto& c : pred.conditions) {
      // share = count / seen against num / den, cross-multiplied (both denominators positive).
      const std::int64_t lhs = static_cast<std::int64_t>(perceived[static_cast<std::size_t>(c.role)]) * c.den;
      const std::int64_t rhs = c.num * static_cast<std::int64_t>(seen);
      bool ok = false;
      switch (c.op) {
        case Op::Less: ok = lhs < rhs; break;
        case Op::LessEqual: ok = lhs <= rhs; break;
        case Op::Greater: ok = lhs > rhs; break;
        case Op::GreaterEqual: ok = lhs >= rhs; break;
        case Op::Equal: ok = lhs == rhs; break;
        case Op::NotEqual: ok = lhs != rhs; break;
      }
      if (!ok) {
        holds = false;
        break;
      }
    }
    if (holds) return pred.obs;
  }
  return -1;
}

thread_local std::vector<std::uint32_t> PopulationWorld::next_roles_;

ObsId PopulationWorld::observation_of_reading(RoleId own, const std::vector<std::uint32_t>& others_read) const {
  std::vector<std::uint32_t> read = others_read;
  if (spec_.view_self) ++read[static_cast<std::size_t>(own)];  // a robot knows its own role
  return observation_of(own, read, static_cast<std::uint32_t>(spec_.view_others) + (spec_.view_self ? 1u : 0u));
}

// The distribution of the observation: sum over the views (who is seen, hypergeometric) and the
// readings of them (misperception, a multinomial per role seen) of the predicate that holds first.
template <class Number, class Chance>
void PopulationWorld::observe_as(const std::uint32_t* roles, RoleId own, std::vector<Chance>& out) const {
  constexpr bool exact = std::is_same_v<Number, mpq_class>;
  const Population& p = spec_;
  std::vector<std::uint32_t> others(roles, roles + roles_);
  --others[static_cast<std::size_t>(own)];
  const std::uint32_t k = static_cast<std::uint32_t>(p.view_others);
  const std::uint32_t seen = k + (p.view_self ? 1u : 0u);
  std::vector<Number> by_obs(static_cast<std::size_t>(model_.world.observations.size()), Number(0));
  std::vector<char> seen_obs(by_obs.size(), 0);
  Number views(0);
  if constexpr (exact) views = mpq_class(binom(robots_ - 1, k));
  else views = binom_d(robots_ - 1, k);

  std::vector<std::uint32_t> read(roles_);
  auto record = [&](const std::vector<std::uint32_t>& perceived, const Number& w) {
    std::copy(perceived.begin(), perceived.end(), read.begin());
    if (p.view_self) ++read[static_cast<std::size_t>(own)];  // a robot knows its own role
    const int x = observation_of(own, read, seen);
    if (x >= 0) {
      by_obs[static_cast<std::size_t>(x)] += w;
      seen_obs[static_cast<std::size_t>(x)] = 1;
    }
  };

  for_each_composition(others, k, [&](const std::vector<std::uint32_t>& v) {
    Number w(1);
    for (std::size_t r = 0; r < roles_; ++r) {
      if constexpr (exact) w *= mpq_class(binom(others[r], v[r]));
      else w *= binom_d(others[r], v[r]);
    }
    w /= views;
    if (p.misperceive.empty()) {
      record(v, w);
      return;
    }
    // Misperception: each seen robot of role r is read as r' with misperceive[r][r'], else as r;
    // the readings of the v[r] robots of role r are a multinomial, combined over roles.
    std::map<std::vector<std::uint32_t>, Number> readings{{std::vector<std::uint32_t>(roles_, 0), Number(1)}};
    for (std::size_t r = 0; r < roles_; ++r) {
      if (v[r] == 0) continue;
      std::vector<Number> q(roles_, Number(0));
      Number stay(1);
      for (std::size_t t = 0; t < roles_; ++t) {
        if (t == r) continue;
        if constexpr (exact) q[t] = p.misperceive[r][t].exact();
        else q[t] = p.misperceive[r][t].value();
        stay -= q[t];
      }
      q[r] = stay;
      std::vector<std::uint32_t> cap(roles_, v[r]);
      std::map<std::vector<std::uint32_t>, Number> next;
      for_each_composition(cap, v[r], [&](const std::vector<std::uint32_t>& split) {
        // v[r]! / prod split! * prod q^split
        Number c(1);
        std::uint32_t left = v[r];
        for (std::size_t t = 0; t < roles_; ++t) {
          if constexpr (exact) {
            c *= mpq_class(binom(left, split[t]));
            mpq_class pw;
            mpz_pow_ui(pw.get_num_mpz_t(), q[t].get_num_mpz_t(), split[t]);
            mpz_pow_ui(pw.get_den_mpz_t(), q[t].get_den_mpz_t(), split[t]);
            pw.canonicalize();
            c *= pw;
          } else {
            c *= binom_d(left, split[t]) * std::pow(q[t], static_cast<double>(split[t]));
          }
          left -= split[t];
        }
        if (c == Number(0)) return;
        for (const auto& [read, pr] : readings) {
          std::vector<std::uint32_t> sum = read;
          for (std::size_t t = 0; t < roles_; ++t) sum[t] += split[t];
          next[sum] += pr * c;
        }
      });
      readings.swap(next);
    }
    for (const auto& [read, pr] : readings) record(read, w * pr);
  });
  out.clear();
  for (ObsId x : observations_) {  // file order, each observation once
    const auto k = static_cast<std::size_t>(x);
    if (!seen_obs[k] || by_obs[k] == Number(0)) continue;
    if constexpr (exact) {
      mpq_class v = by_obs[k];
      v.canonicalize();
      out.push_back({x, Probability(v)});
    } else {
      out.push_back({x, by_obs[k]});
    }
  }
}

void PopulationWorld::observe(StateId, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<Probability>>& out) const {
  observe_as<mpq_class>(roles, own, out);
}

void PopulationWorld::observe(StateId, const std::uint32_t* roles, RoleId own, std::vector<ObservationChance<double>>& out) const {
  if (fast_tables()) observe_fast(roles, own, out);
  else observe_as<double>(roles, own, out);
}

ActionOutcome<Probability>::Kind PopulationWorld::verdict(StateId s, const std::uint32_t* roles, StateId* entered) const {
  using K = ActionOutcome<Probability>::Kind;
  // A child's allocation wins over any other (the text's R70 Y30 is the 2nd and the 4th state).
  for (StateId c : model_.task.children[static_cast<std::size_t>(s)])
    if (in_target(c, roles)) {
      *entered = c;
      return model_.task.is_terminal(c) ? K::Success : K::Move;
    }
  if (in_target(s, roles)) return K::Stay;  // back in the current state's own allocation: no event
  for (StateId u = 0; u < model_.state_count(); ++u)
    if (u != s && in_target(u, roles)) return K::Failure;  // a target reached out of order
  const auto& corridor = spec_.corridor.empty() ? std::vector<ShareCondition>{} : spec_.corridor[static_cast<std::size_t>(s)];
  for (const auto& c : corridor)
    if (!c.holds(share_of(roles[static_cast<std::size_t>(c.role)], robots_))) return K::Failure;  // left the corridor
  return K::Stay;
}

void PopulationWorld::apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<Probability>>& out) const {
  using K = ActionOutcome<Probability>::Kind;
  out.clear();
  const RoleId to = switch_role(a);
  const auto& sw = spec_.switches.at(static_cast<std::size_t>(a));
  if (to < 0 || to == own || sw->p.is_zero()) {  // nothing changes (validation makes every action a switch)
    out.push_back({K::Stay, -1, own, Probability::one()});
    return;
  }
  std::vector<std::uint32_t> next(roles, roles + roles_);
  --next[static_cast<std::size_t>(own)];
  ++next[static_cast<std::size_t>(to)];
  StateId entered = -1;
  const K kind = verdict(s, next.data(), &entered);
  out.push_back({kind, entered, to, sw->p});
  if (!sw->p.is_one()) out.push_back({K::Stay, -1, own, Probability(1 - sw->p.exact())});
}

void PopulationWorld::apply(StateId s, const std::uint32_t* roles, RoleId own, ActionId a, std::vector<ActionOutcome<double>>& out) const {
  // The same as the exact form, without rationals: the Monte Carlo engine calls it for every action.
  using K = ActionOutcome<double>::Kind;
  out.clear();
  const RoleId to = switch_role(a);
  const auto& sw = spec_.switches.at(static_cast<std::size_t>(a));
  if (to < 0 || to == own || sw->p.is_zero()) {
    out.push_back({K::Stay, -1, own, 1.0});
    return;
  }
  next_roles_.assign(roles, roles + roles_);
  --next_roles_[static_cast<std::size_t>(own)];
  ++next_roles_[static_cast<std::size_t>(to)];
  StateId entered = -1;
  const auto kind = static_cast<K>(verdict(s, next_roles_.data(), &entered));
  out.push_back({kind, entered, to, sw->p.value()});
  if (!sw->p.is_one()) out.push_back({K::Stay, -1, own, 1.0 - sw->p.value()});
}

bool PopulationWorld::inert(StateId, RoleId own, ActionId a) const {
  const RoleId to = switch_role(a);
  return to < 0 || to == own || spec_.switches[static_cast<std::size_t>(a)]->p.is_zero();
}

std::optional<Probability> PopulationWorld::idle_probability(RoleId own, ActionId a) const {
  const RoleId to = switch_role(a);
  if (to < 0 || to == own) return std::nullopt;
  const Probability& p = spec_.switches[static_cast<std::size_t>(a)]->p;
  if (p.is_zero() || p.is_one()) return std::nullopt;
  return Probability(1 - p.exact());
}

std::vector<ObservationChance<Probability>> PopulationWorld::observation_profile(StateId s) const {
  // A robot drawn uniformly at the target: its role r with probability n_r / N.
  const auto& n = nominal_[static_cast<std::size_t>(s)];
  std::map<int, mpq_class> mix;
  std::vector<ObservationChance<Probability>> one;
  for (std::size_t r = 0; r < roles_; ++r) {
    if (n[r] == 0) continue;
    observe(s, n.data(), static_cast<RoleId>(r), one);
    for (const auto& c : one) mix[c.obs] += c.p.exact() * share_of(n[r], robots_);
  }
  std::vector<ObservationChance<Probability>> out;
  for (ObsId x : observations_) {
    auto it = mix.find(x);
    if (it == mix.end() || sgn(it->second) == 0) continue;
    mpq_class v = it->second;
    v.canonicalize();
    out.push_back({x, Probability(v)});
  }
  return out;
}

}  // namespace mrsc
