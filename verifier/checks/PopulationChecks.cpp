// Perceptual aliasing of a population world, read off the observation profiles at the targets
// (WorldFunctions::observation_profile) and the targets' differences along the task edges.
#include "mrsc/verifier/checks/PopulationChecks.hpp"

#include "mrsc/parse/ModelWriter.hpp"
#include "mrsc/verifier/checks/Text.hpp"
#include "mrsc/world/WorldFunctions.hpp"

#include <algorithm>
#include <map>

namespace mrsc {

namespace T = checks_text;

namespace {

std::size_t z(int i) { return static_cast<std::size_t>(i); }

// The switches (from, to) that help from s towards one of its children.
std::vector<std::pair<int, int>> helpful_switches(const Model& m, StateId s) {
  std::vector<std::pair<int, int>> out;
  const int R = m.population->roles.size();
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < R; ++b)
      if (a != b && switch_helps(m, s, a, b)) out.emplace_back(a, b);
  return out;
}

std::string switches_text(const Model& m, const std::vector<std::pair<int, int>>& sw) {
  std::vector<std::string> parts;
  for (const auto& [a, b] : sw) parts.push_back(m.population->roles.name(a) + " to " + m.population->roles.name(b));
  return parts.empty() ? std::string("none") : T::join(parts, " and ");
}

}  // namespace

bool switch_helps(const Model& m, StateId s, int from, int to) {
  const auto& targets = m.population->targets;
  for (StateId c : m.task.children[z(s)]) {
    const auto& now = targets[z(s)].share;
    const auto& next = targets[z(c)].share;
    if (next[z(from)] < now[z(from)] && next[z(to)] > now[z(to)]) return true;
  }
  return false;
}

std::vector<Finding> check_population(const Model& m) {
  std::vector<Finding> out;
  if (!m.population) return out;
  const auto world = make_world(m);
  std::vector<StateId> states;
  for (StateId s = 0; s < m.state_count(); ++s)
    if (!m.task.is_terminal(s)) states.push_back(s);
  std::vector<std::map<ObsId, mpq_class>> profile(z(m.state_count()));
  for (StateId s : states)
    for (const auto& c : world->observation_profile(s)) profile[z(s)][c.obs] = c.p.exact();
  auto loc_of = [&](StateId s) { return z(s) < m.world.state_loc.size() ? m.world.state_loc[z(s)] : SourceLoc{}; };

  // States that look alike but must be left differently.
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      const StateId a = states[i], b = states[j];
      if (profile[z(a)] != profile[z(b)]) continue;
      const auto ha = helpful_switches(m, a), hb = helpful_switches(m, b);
      if (ha == hb) continue;
      Finding f;
      f.severity = Severity::Warning;
      f.code = "aliased-targets";
      f.loc = loc_of(b);
      f.states = {a, b};
      f.message = m.state_name(a) + " and " + m.state_name(b) + " have the same allocation as far as a robot can see (identical observation "
                  "distributions at their targets), but from " + m.state_name(a) + " the task needs switches " + switches_text(m, ha) +
                  " and from " + m.state_name(b) + " " + switches_text(m, hb) +
                  ": a stateless, non-communicating controller cannot know which to make (Section 5.2.3.1); internal state or "
                  "communication must tell them apart.";
      out.push_back(std::move(f));
    }

  // Act rules whose switch helps in one state where their observation occurs and harms in another.
  if (!m.controller) return out;
  const Controller& c = *m.controller;
  const auto& predicates = m.population->observations;
  for (std::size_t k = 0; k < c.act.size(); ++k) {
    const ActRule& r = c.act[k];
    if (r.p.is_zero()) continue;
    const int to = [&] {
      const auto& sw = m.population->switches;
      return z(r.action) < sw.size() && sw[z(r.action)] ? sw[z(r.action)]->role : -1;
    }();
    if (to < 0) continue;
    // The roles a robot making this observation can hold: the predicate's self roles, else any.
    std::vector<int> roles;
    for (const auto& p : predicates)
      if (p.obs == r.on) {
        if (p.self.empty())
          for (int x = 0; x < m.population->roles.size(); ++x) roles.push_back(x);
        else roles.insert(roles.end(), p.self.begin(), p.self.end());
      }
    std::sort(roles.begin(), roles.end());
    roles.erase(std::unique(roles.begin(), roles.end()), roles.end());
    std::vector<StateId> helps, harms;
    for (StateId s : states) {
      if (!profile[z(s)].count(r.on)) continue;
      bool good = false, bad = false;
      for (int from : roles) {
        if (from == to) continue;
        (switch_helps(m, s, from, to) ? good : bad) = true;
      }
      if (good) helps.push_back(s);
      if (bad && !good) harms.push_back(s);
    }
    if (helps.empty() || harms.empty()) continue;
    const bool guarded = r.in != kAnyIState || !r.needs.empty();
    Finding f;
    f.severity = guarded ? Severity::Note : Severity::Warning;
    f.code = "troublesome-aliasing";
    f.loc = r.loc;
    f.states = harms;
    f.related_states = helps;
    f.observations = {r.on};
    f.actions = {r.action};
    f.rules = {rule_text(m, r)};
    f.message = rule_text(m, r) + " switches a robot to " + m.population->roles.name(to) + " on " + m.obs_name(r.on) +
                ", which helps towards the next target in " + T::states_and(m, helps) + " but not in " + T::states_and(m, harms) +
                ", where " + m.obs_name(r.on) + " occurs as well" +
                (guarded ? std::string("; the rule names an internal state or needs messages, which may keep it from firing there "
                                       "(mrsc analyze tells whether it does).")
                         : std::string(": perceptual aliasing a stateless controller cannot resolve (Section 5.2.3.1)."));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace mrsc
