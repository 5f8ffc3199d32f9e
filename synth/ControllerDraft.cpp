// Turns a ControllerDraft into the model's Controller (ids, sorted needs), and the probability helpers
// that keep written controllers exact decimals (Table 5.4 prints four).
#include "mrsc/synth/ControllerDraft.hpp"

#include <algorithm>
#include <cmath>

namespace mrsc::synth {

Controller build_controller(const ControllerDraft& d) {
  Controller c;
  c.initial = c.istates.intern(d.initial);
  for (const auto& m : d.istates) c.istates.intern(m);
  for (const auto& m : d.messages) c.messages.intern(m);
  auto state_id = [&](const std::string& name) { return name == "*" ? kAnyIState : c.istates.intern(name); };
  for (const auto& r : d.istate) {
    IStateRule rule;
    rule.in = state_id(r.in);
    rule.on = r.on;
    rule.to = c.istates.intern(r.to);
    rule.p = r.p;
    c.istate.push_back(rule);
  }
  for (const auto& r : d.comm) {
    CommRule rule;
    rule.on = r.on;
    rule.send = c.messages.intern(r.send);
    rule.p = r.p;
    c.comm.push_back(rule);
  }
  for (const auto& r : d.act) {
    ActRule rule;
    rule.on = r.on;
    rule.in = state_id(r.in);
    for (const auto& m : r.needs) rule.needs.push_back(c.messages.intern(m));
    std::sort(rule.needs.begin(), rule.needs.end());
    rule.needs.erase(std::unique(rule.needs.begin(), rule.needs.end()), rule.needs.end());
    rule.action = r.action;
    rule.p = r.p;
    c.act.push_back(rule);
  }
  return c;
}

Model with_controller(const Model& model, const ControllerDraft& draft) {
  Model m = model;
  m.controller = build_controller(draft);
  return m;
}

ControllerDraft act_only_draft(const std::vector<ActRule>& rules) {
  ControllerDraft d;
  for (const ActRule& r : rules) {
    DraftAct a;
    a.on = r.on;
    a.action = r.action;
    a.p = r.p;
    d.act.push_back(a);
  }
  return d;
}

Probability decimal_probability(double p, int digits, bool keep_positive, bool up) {
  mpz_class scale = 1;
  for (int i = 0; i < digits; ++i) scale *= 10;
  const double s = scale.get_d();
  const double x = std::clamp(p, 0.0, 1.0) * s;
  // Up: ceil, but a value within rounding noise of a grid point stays there.
  double k = up ? std::ceil(x - 1e-9 * s) : std::nearbyint(x);
  k = std::clamp(k, 0.0, s);
  if (keep_positive && p > 0 && k < 1) k = 1;
  return Probability(mpq_class(mpz_class(static_cast<unsigned long>(k)), scale));
}

Probability exact_probability(double p) { return Probability(mpq_class(std::clamp(p, 0.0, 1.0))); }

}  // namespace mrsc::synth
