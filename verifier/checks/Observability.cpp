// The observability checks of `mrsc check` (issue 4, section 1; dissertation Section 4.2.4.2).
// Exact: observation probabilities are compared as the rationals of the model file.
#include "mrsc/verifier/checks/Observability.hpp"

#include "mrsc/verifier/checks/Text.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mrsc {

namespace T = checks_text;

namespace {

// The observation distribution that characterises each task state (WorldFunctions::
// observation_profile: O(s, .) of a task-graph world, a robot at the target of a population world).
std::vector<std::vector<ObservationChance<Probability>>> profiles(const Model& model) {
  const auto world = make_world(model);
  std::vector<std::vector<ObservationChance<Probability>>> out(static_cast<std::size_t>(model.state_count()));
  for (StateId s = 0; s < model.state_count(); ++s)
    if (!model.task.is_terminal(s)) out[static_cast<std::size_t>(s)] = world->observation_profile(s);
  return out;
}

mpq_class nothing_of(const std::vector<ObservationChance<Probability>>& profile) {
  mpq_class rest(1);
  for (const auto& w : profile) rest -= w.p.exact();
  return sgn(rest) < 0 ? mpq_class(0) : rest;
}

ObservationDistance distance(const std::vector<ObservationChance<Probability>>& pa, const std::vector<ObservationChance<Probability>>& pb,
                             StateId a, StateId b) {
  // Σ over the union of both listings plus "nothing observed"; halved at the end.
  std::map<ObsId, mpq_class> diff;
  for (const auto& w : pa) diff[w.obs] += w.p.exact();
  for (const auto& w : pb) diff[w.obs] -= w.p.exact();
  mpq_class sum = abs(nothing_of(pa) - nothing_of(pb));
  for (const auto& [x, d] : diff) sum += abs(d);
  ObservationDistance out;
  out.a = a;
  out.b = b;
  out.exact = sum / 2;
  out.exact.canonicalize();
  out.value = out.exact.get_d();
  return out;
}

std::vector<std::vector<ObsId>> sets_of(const Model& model, const std::vector<std::vector<ObservationChance<Probability>>>& profile) {
  std::vector<std::vector<ObsId>> sets(static_cast<std::size_t>(model.state_count()));
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    auto& set = sets[static_cast<std::size_t>(s)];
    for (const auto& w : profile[static_cast<std::size_t>(s)])
      if (!w.p.is_zero()) set.push_back(w.obs);
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  return sets;
}

std::vector<std::vector<ObsId>> unique_of(const Model& model, const std::vector<std::vector<ObsId>>& sets) {
  std::vector<int> occurs(static_cast<std::size_t>(model.world.observations.size()), 0);
  for (const auto& set : sets)
    for (ObsId x : set) ++occurs[static_cast<std::size_t>(x)];
  std::vector<std::vector<ObsId>> unique(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (ObsId x : sets[s])
      if (occurs[static_cast<std::size_t>(x)] == 1) unique[s].push_back(x);
  return unique;
}

using Distribution = std::vector<std::pair<ObsId, mpq_class>>;  // ascending ObsId, zero entries dropped

Distribution distribution(const std::vector<ObservationChance<Probability>>& profile) {
  std::map<ObsId, mpq_class> d;
  for (const auto& w : profile) d[w.obs] += w.p.exact();
  Distribution out;
  for (const auto& [x, p] : d)
    if (sgn(p) != 0) out.emplace_back(x, p);
  return out;
}

// The grouped subset relation: one pass over the distinct observation sets, each compared only with
// the sets that contain its rarest observation (an inverted index), never state by state.
std::vector<UnobservableGroup> unobservable_groups(const Model& model, const ObservabilityReport& r) {
  std::map<std::vector<ObsId>, int> index;  // distinct non-empty set -> group
  std::vector<std::vector<ObsId>> sets;
  std::vector<std::vector<StateId>> members;
  for (StateId s : r.states) {
    const auto& set = r.observation_set[static_cast<std::size_t>(s)];
    if (set.empty()) continue;  // reported once as blind, not as a subset of everything
    auto [it, fresh] = index.try_emplace(set, static_cast<int>(sets.size()));
    if (fresh) {
      sets.push_back(set);
      members.emplace_back();
    }
    members[static_cast<std::size_t>(it->second)].push_back(s);
  }
  std::vector<std::vector<int>> containing(static_cast<std::size_t>(model.world.observations.size()));
  for (std::size_t g = 0; g < sets.size(); ++g)
    for (ObsId x : sets[g]) containing[static_cast<std::size_t>(x)].push_back(static_cast<int>(g));
  std::vector<UnobservableGroup> out;
  for (std::size_t g = 0; g < sets.size(); ++g) {
    const auto& a = sets[g];
    ObsId rarest = a.front();
    for (ObsId x : a)
      if (containing[static_cast<std::size_t>(x)].size() < containing[static_cast<std::size_t>(rarest)].size()) rarest = x;
    std::vector<StateId> supersets;
    for (int h : containing[static_cast<std::size_t>(rarest)]) {
      const auto& b = sets[static_cast<std::size_t>(h)];
      if (static_cast<std::size_t>(h) == g || b.size() <= a.size() || !std::includes(b.begin(), b.end(), a.begin(), a.end())) continue;
      supersets.insert(supersets.end(), members[static_cast<std::size_t>(h)].begin(), members[static_cast<std::size_t>(h)].end());
    }
    if (members[g].size() < 2 && supersets.empty()) continue;
    std::sort(supersets.begin(), supersets.end());
    UnobservableGroup u;
    u.states = members[g];
    if (supersets.size() > UnobservableGroup::kMaxSupersets) {
      u.more_supersets = supersets.size() - UnobservableGroup::kMaxSupersets;
      supersets.resize(UnobservableGroup::kMaxSupersets);
    }
    u.supersets = std::move(supersets);
    out.push_back(std::move(u));
  }
  // In file order of each group's first state.
  std::sort(out.begin(), out.end(), [&](const UnobservableGroup& x, const UnobservableGroup& y) {
    return std::find(r.states.begin(), r.states.end(), x.states.front()) < std::find(r.states.begin(), r.states.end(), y.states.front());
  });
  return out;
}

// The total-variation distance in doubles, for the scan; the winner is recomputed exactly.
double distance_d(const std::vector<std::pair<ObsId, double>>& a, double na, const std::vector<std::pair<ObsId, double>>& b, double nb) {
  double sum = std::fabs(na - nb);
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) sum += a[i++].second;
    else if (i == a.size() || b[j].first < a[i].first) sum += b[j++].second;
    else sum += std::fabs(a[i++].second - b[j++].second);
  }
  return sum / 2;
}

}  // namespace

std::vector<std::vector<ObsId>> observation_sets(const Model& model) { return sets_of(model, profiles(model)); }

std::vector<std::vector<ObsId>> unique_observations(const Model& model) { return unique_of(model, observation_sets(model)); }

ObservationDistance observation_distance(const Model& model, StateId a, StateId b) {
  const auto p = profiles(model);
  return distance(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)], a, b);
}

ObservabilityReport observability(const Model& model) {
  ObservabilityReport r;
  const auto profile = profiles(model);
  r.observation_set = sets_of(model, profile);
  r.unique = unique_of(model, r.observation_set);
  for (StateId s = 0; s < model.state_count(); ++s)
    if (!model.task.is_terminal(s)) r.states.push_back(s);

  for (StateId s : r.states)
    if (r.observation_set[static_cast<std::size_t>(s)].empty()) r.blind.push_back(s);
  r.unobservable = unobservable_groups(model, r);

  // Identical distributions: equal exact O(s, .) (then "nothing observed" is equal too). Grouped by
  // the canonical listing.
  std::map<Distribution, std::vector<StateId>> groups;
  std::vector<Distribution> order;
  for (StateId s : r.states) {
    Distribution key = distribution(profile[static_cast<std::size_t>(s)]);
    auto [it, fresh] = groups.try_emplace(key);
    if (fresh) order.push_back(key);
    it->second.push_back(s);
  }
  for (const auto& key : order)
    if (groups[key].size() >= 2) r.identical.push_back(groups[key]);

  // The closest pair. Two identical states are at distance 0: the first such pair in file order.
  if (!r.identical.empty()) {
    const StateId a = r.identical.front()[0], b = r.identical.front()[1];
    r.closest = distance(profile[static_cast<std::size_t>(a)], profile[static_cast<std::size_t>(b)], a, b);
    return r;
  }
  if (r.states.size() < 2) return r;
  if (r.states.size() > ObservabilityReport::kMaxClosestStates) {
    r.closest_skipped = std::to_string(r.states.size()) + " states with distinct observation distributions, more than " +
                        std::to_string(ObservabilityReport::kMaxClosestStates) + " (every pair would be compared)";
    return r;
  }
  // Every pair in doubles, then exactly among those within rounding of the smallest (first in file
  // order on an exact tie, as a scan of the pairs in order would give).
  const std::size_t n = r.states.size();
  std::vector<std::vector<std::pair<ObsId, double>>> dist(n);
  std::vector<double> nothing(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p_i = profile[static_cast<std::size_t>(r.states[i])];
    for (const auto& [x, p] : distribution(p_i)) dist[i].emplace_back(x, p.get_d());
    nothing[i] = nothing_of(p_i).get_d();
  }
  double best = 2;
  std::vector<double> d(n * (n - 1) / 2);
  for (std::size_t i = 0, k = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j, ++k) best = std::min(best, d[k] = distance_d(dist[i], nothing[i], dist[j], nothing[j]));
  constexpr int kExactCandidates = 256;
  int candidates = 0;
  for (std::size_t i = 0, k = 0; i < n && candidates < kExactCandidates; ++i)
    for (std::size_t j = i + 1; j < n && candidates < kExactCandidates; ++j, ++k) {
      if (d[k] > best + 1e-12) continue;
      ++candidates;
      ObservationDistance e = distance(profile[static_cast<std::size_t>(r.states[i])], profile[static_cast<std::size_t>(r.states[j])], r.states[i], r.states[j]);
      if (!r.closest || e.exact < r.closest->exact) r.closest = e;
    }
  return r;
}

std::vector<Finding> check_observability(const Model& model, const ObservabilityReport& r) {
  std::vector<Finding> out;
  auto loc_of = [&](StateId s) {
    return static_cast<std::size_t>(s) < model.world.state_loc.size() ? model.world.state_loc[static_cast<std::size_t>(s)] : SourceLoc{};
  };
  const std::string consequence =
      "no DAct-NoIS-Comm controller can guarantee correct task execution, even without sensing or action noise "
      "(Section 4.2.4.2)";

  for (StateId s : r.blind) {
    Finding f;
    f.severity = Severity::Warning;
    f.code = "blind-state";
    f.loc = loc_of(s);
    f.states = {s};
    f.message = model.state_name(s) + " gives no observation at all (its observation set is empty, a subset of every "
                "other state's): robots there never act on what they see, and " + consequence + ".";
    out.push_back(std::move(f));
  }

  for (const UnobservableGroup& g : r.unobservable) {
    const auto& set = r.observation_set[static_cast<std::size_t>(g.states.front())];
    Finding f;
    f.severity = Severity::Warning;
    f.code = "unobservable-state";
    f.loc = loc_of(g.states.front());
    f.states = g.states;
    f.related_states = g.supersets;
    f.observations = set;
    const bool one = g.states.size() == 1;
    std::string text;
    if (!one)
      text = T::states_and(model, g.states) + " give the same observation set " + T::obs_set(model, set) +
             ": each is fundamentally unobservable with respect to the others";
    if (!g.supersets.empty())
      text += (one ? model.state_name(g.states.front()) + " is fundamentally unobservable: every observation it can give, " +
                         T::obs_set(model, set) + ", can"
                   : "; every observation they can give can") +
              " also be made in " + T::states_and(model, g.supersets, g.more_supersets);
    f.message = text + "; " + consequence + ".";
    out.push_back(std::move(f));
  }

  for (const auto& group : r.identical) {
    Finding f;
    f.severity = Severity::Warning;
    f.code = "identical-observations";
    f.loc = loc_of(group.front());
    f.states = group;
    f.observations = r.observation_set[static_cast<std::size_t>(group.front())];
    f.message = T::states_and(model, group) + " have identical observation distributions: no stateless, "
                "non-communicating controller can tell them apart, whatever its probabilities.";
    out.push_back(std::move(f));
  }

  if (!r.closest_skipped.empty()) {
    Finding f;
    f.severity = Severity::Note;
    f.code = "observation-distance";
    f.message = "the least observable pair of task states was not computed: " + r.closest_skipped + ".";
    out.push_back(std::move(f));
  }
  if (r.closest) {
    Finding f;
    f.severity = Severity::Note;
    f.code = "observation-distance";
    f.loc = loc_of(r.closest->a);
    f.states = {r.closest->a, r.closest->b};
    f.message = "the least observable pair of task states is " + model.state_name(r.closest->a) + " and " +
                model.state_name(r.closest->b) + ": the total-variation distance between their observation distributions is " +
                exact_text(r.closest->exact) + " (0: indistinguishable, 1: never confused).";
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<Finding> check_observability(const Model& model) { return check_observability(model, observability(model)); }

}  // namespace mrsc
