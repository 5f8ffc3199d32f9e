// Writes a Model as `mrsc/1` YAML (read back by ModelReader to the same model) and prints rules
// in the dissertation's table notation (Tables 5.1-5.4).
#include "mrsc/parse/ModelWriter.hpp"

#include "mrsc/model/Errors.hpp"

#include <cctype>
#include <sstream>

namespace mrsc {
namespace {

bool plain_safe(const std::string& s) {
  if (s.empty()) return false;
  static const char* const kNullish[] = {"null", "Null", "NULL", "~"};
  for (const char* n : kNullish)
    if (s == n) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

// A key or value in the YAML file: plain when that reads back as the same text, else quoted.
std::string y(const std::string& s) { return plain_safe(s) ? s : quoted(s); }

// A probability as the file writes it: a literal plain, an expression quoted (it may start with '-'
// or hold '*', which YAML would read as a sequence or an alias).
std::string prob(const Probability& p) { return p.expression() ? quoted(p.source_text()) : p.text(); }

std::string istate_name(const Controller& c, IStateId m) { return m == kAnyIState ? "*" : c.istates.name(m); }

std::string outcome_name(const Model& m, const Outcome& o) {
  switch (o.kind) {
    case Outcome::Kind::Fail: return "fail";
    case Outcome::Kind::Stay: return "stay";
    case Outcome::Kind::Task: return m.state_name(o.target);
  }
  return "fail";
}

}  // namespace

std::string display_name(const std::string& name) { return name; }

namespace {

// The rules in table notation with the probability's text given: its value (messages, reports) or
// the expression as written (the model file).
std::string istate_text(const Model& model, const IStateRule& r, const std::string& p) {
  const Controller& c = *model.controller;
  return "IState(" + istate_name(c, r.in) + ", " + model.obs_name(r.on) + ", " + c.istates.name(r.to) + ") = " + p;
}

std::string comm_text(const Model& model, const CommRule& r, const std::string& p) {
  const Controller& c = *model.controller;
  return "Comm(" + model.obs_name(r.on) + ", " + c.messages.name(r.send) + ") = " + p;
}

std::string act_text(const Model& model, const ActRule& r, const std::string& p) {
  const Controller& c = *model.controller;
  std::string needs;
  for (MessageId m : r.needs) needs += (needs.empty() ? "" : ", ") + c.messages.name(m);
  return "Act(" + model.obs_name(r.on) + ", " + istate_name(c, r.in) + ", {" + needs + "}, " + model.action_name(r.action) + ") = " + p;
}

std::string written(const IStateRule& r, const Model& m) { return istate_text(m, r, r.p.source_text()); }
std::string written(const CommRule& r, const Model& m) { return comm_text(m, r, r.p.source_text()); }
std::string written(const ActRule& r, const Model& m) { return act_text(m, r, r.p.source_text()); }

}  // namespace

std::string rule_text(const Model& model, const IStateRule& r) { return istate_text(model, r, r.p.text()); }
std::string rule_text(const Model& model, const CommRule& r) { return comm_text(model, r, r.p.text()); }
std::string rule_text(const Model& model, const ActRule& r) { return act_text(model, r, r.p.text()); }

std::string write_model_yaml(const Model& m) {
  // Only task-graph worlds are written (mrsc synth and mrsc construction make them); writing a
  // population world as one would silently drop it.
  if (m.population) throw InputError(SourceLoc{m.file, 0, 0}, "writing a population world (world.kind: population) is not supported");
  std::ostringstream o;
  o << "format: mrsc/1\n";
  if (!m.name.empty()) o << "name: " << quoted(m.name) << "\n";
  o << "robots: " << m.robots << "\n";
  if (!m.parameters.empty()) {
    // The current values (after --param) become the written file's values; expressions stay expressions.
    o << "parameters:\n";
    for (const auto& p : m.parameters) {
      o << "  " << p.name << ": ";
      if (p.low && p.high) o << "{value: " << exact_text(p.value) << ", range: [" << exact_text(*p.low) << ", " << exact_text(*p.high) << "]}\n";
      else o << exact_text(p.value) << "\n";
    }
  }
  o << "world:\n";
  o << "  unlisted: " << (m.world.P.unlisted == UnlistedPolicy::Fail ? "fail" : "stay") << "\n";
  o << "  states:\n";
  for (StateId s = 0; s < m.state_count(); ++s) {
    if (m.task.is_terminal(s)) continue;
    o << "    " << y(m.state_name(s)) << ":\n";
    const auto& obs = m.world.O.of(s);
    if (obs.empty()) {
      o << "      observe: {}\n";
    } else {
      o << "      observe:\n";
      for (const auto& w : obs) o << "        " << y(m.obs_name(w.obs)) << ": " << prob(w.p) << "\n";
    }
    const auto& acts = m.world.P.by_state[static_cast<std::size_t>(s)];
    if (!acts.empty()) {
      o << "      act:\n";
      for (const auto& e : acts) {
        o << "        " << y(m.action_name(e.action)) << ": {";
        for (std::size_t i = 0; i < e.outcomes.size(); ++i)
          o << (i ? ", " : "") << y(outcome_name(m, e.outcomes[i])) << ": " << prob(e.outcomes[i].p);
        o << "}\n";
      }
    }
  }
  bool any_trigger = false;
  for (const auto& spec : m.world.action_specs) any_trigger = any_trigger || spec.trigger.has_value();
  if (any_trigger) {
    o << "  actions:\n";
    for (ActionId a = 0; a < m.world.actions.size(); ++a) {
      const auto& spec = m.world.action_specs[static_cast<std::size_t>(a)];
      if (spec.trigger) o << "    " << y(m.action_name(a)) << ": {trigger: " << y(m.obs_name(*spec.trigger)) << "}\n";
    }
  }
  o << "task:\n";
  o << "  start: " << y(m.state_name(m.task.start)) << "\n";
  o << "  terminal: [";
  for (std::size_t i = 0; i < m.task.terminals.size(); ++i) o << (i ? ", " : "") << y(m.state_name(m.task.terminals[i]));
  o << "]\n";
  if (m.task.edges.empty()) {
    o << "  edges: []\n";
  } else {
    o << "  edges:\n";
    for (const auto& e : m.task.edges) o << "    - [" << y(m.state_name(e.from)) << ", " << y(m.state_name(e.to)) << "]\n";
  }
  if (m.controller) {
    const Controller& c = *m.controller;
    o << "controller:\n";
    o << "  class: " << (c.declared ? c.declared->str() : classify(c).str()) << "\n";
    o << "  initial: " << y(c.istates.name(c.initial)) << "\n";
    auto list = [&](const char* key, const auto& rules) {
      if (rules.empty()) return;
      o << "  " << key << ":\n";
      for (const auto& r : rules) o << "    - " << quoted(written(r, m)) << "\n";
    };
    list("istate", c.istate);
    list("comm", c.comm);
    list("act", c.act);
  }
  return o.str();
}

}  // namespace mrsc
