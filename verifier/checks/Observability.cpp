// The observability checks of `mrsc check` (issue 4, section 1; dissertation Section 4.2.4.2).
// Exact: observation probabilities are compared as the rationals of the model file.
#include "verifier/checks/Observability.hpp"

#include "verifier/checks/Text.hpp"
#include "world/WorldFunctions.hpp"

#include <algorithm>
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

  auto set_of = [&](StateId s) -> const std::vector<ObsId>& { return r.observation_set[static_cast<std::size_t>(s)]; };
  for (StateId s : r.states)
    if (set_of(s).empty()) r.blind.push_back(s);

  for (StateId i : r.states) {
    if (set_of(i).empty()) continue;  // reported once as blind, not as a subset of everything
    for (StateId j : r.states) {
      if (i == j) continue;
      const auto& a = set_of(i);
      const auto& b = set_of(j);
      if (!std::includes(b.begin(), b.end(), a.begin(), a.end())) continue;
      bool equal = a == b;
      if (equal && j < i) continue;  // the equal pair was listed from the earlier state
      r.unobservable.push_back(StatePair{i, j, equal});
    }
  }

  // Identical distributions: equal exact O(s, .) (then "nothing observed" is equal too). Grouped by
  // the canonical listing, zero entries dropped.
  std::map<std::vector<std::pair<ObsId, mpq_class>>, std::vector<StateId>> groups;
  std::vector<std::vector<std::pair<ObsId, mpq_class>>> order;
  for (StateId s : r.states) {
    std::map<ObsId, mpq_class> d;
    for (const auto& w : profile[static_cast<std::size_t>(s)]) d[w.obs] += w.p.exact();
    std::vector<std::pair<ObsId, mpq_class>> key;
    for (const auto& [x, p] : d)
      if (sgn(p) != 0) key.emplace_back(x, p);
    auto [it, fresh] = groups.try_emplace(key);
    if (fresh) order.push_back(key);
    it->second.push_back(s);
  }
  for (const auto& key : order)
    if (groups[key].size() >= 2) r.identical.push_back(groups[key]);

  for (std::size_t i = 0; i < r.states.size(); ++i)
    for (std::size_t j = i + 1; j < r.states.size(); ++j) {
      ObservationDistance d = distance(profile[static_cast<std::size_t>(r.states[i])], profile[static_cast<std::size_t>(r.states[j])], r.states[i], r.states[j]);
      if (!r.closest || d.exact < r.closest->exact) r.closest = d;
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

  for (const StatePair& p : r.unobservable) {
    const auto& set = r.observation_set[static_cast<std::size_t>(p.subset)];
    Finding f;
    f.severity = Severity::Warning;
    f.code = "unobservable-state";
    f.loc = loc_of(p.subset);
    f.states = {p.subset, p.superset};
    f.observations = set;
    if (p.equal) {
      f.message = model.state_name(p.subset) + " and " + model.state_name(p.superset) + " give the same observation set " +
                  T::obs_set(model, set) + ": each is fundamentally unobservable with respect to the other; " + consequence + ".";
    } else {
      f.message = model.state_name(p.subset) + " is fundamentally unobservable: every observation it can give, " +
                  T::obs_set(model, set) + ", can also be made in " + model.state_name(p.superset) + "; " + consequence + ".";
    }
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
