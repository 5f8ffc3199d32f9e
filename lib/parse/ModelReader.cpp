// Reads an `mrsc/1` model file (docs/model-format.md) into the plain Model of Chapter 3.
// Structure and names are checked here; graph-level checks (DAG, paths, triggers) in ModelValidate.cpp.
#include "mrsc/parse/ModelReader.hpp"

#include "mrsc/model/Parameters.hpp"
#include "mrsc/parse/ModelValidate.hpp"
#include "mrsc/parse/ParameterValidate.hpp"
#include "mrsc/parse/PopulationReader.hpp"
#include "mrsc/parse/RuleText.hpp"
#include "mrsc/parse/YamlNodes.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>


namespace mrsc {

std::string Diagnostic::str() const {
  const char* sev = severity == Severity::Error ? "error" : severity == Severity::Warning ? "warning" : "note";
  return loc.str() + ": " + sev + ": " + message;
}

namespace {

constexpr const char* kFormat = "mrsc/1";

class Reader {
public:
  explicit Reader(const std::string& file) : y_(file) {}

  ReadResult read(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) throw InputError(SourceLoc{y_.file(), 1, 1}, "the file is empty; expected an mrsc/1 model");
    if (!root.IsMap()) y_.fail(root, "the model file must be a mapping with the keys format, robots, world, task (and controller)");
    y_.entries(root, "the model", {"format", "name", "robots", "parameters", "world", "task", "controller"});
    model_.file = y_.file();

    YAML::Node format = root["format"];
    if (!format) y_.fail(root, "missing 'format: mrsc/1' (every model file has it, by convention as its first line)");
    std::string f = y_.scalar(format, "format");
    if (f != kFormat) y_.fail(format, "unknown format '" + f + "'; expected '" + kFormat + "'");

    if (YAML::Node name = root["name"]) model_.name = y_.scalar(name, "name");

    YAML::Node robots = y_.required(root, "robots", "the model");
    model_.robots = static_cast<int>(y_.integer(robots, "robots", 1, 1000000));
    model_.robots_loc = y_.loc(robots);

    if (YAML::Node params = root["parameters"]) read_parameters(params);

    YAML::Node world = y_.required(root, "world", "the model");
    YAML::Node task = y_.required(root, "task", "the model");
    y_.entries(world, "world");  // a mapping, no duplicate keys; the keys are checked by kind below
    std::string kind = "task-graph";
    if (YAML::Node k = world["kind"]) kind = y_.scalar(k, "world.kind");
    if (kind == "population") {
      // Section 5.2: the world state is the robots' own allocation over roles (docs/model-format.md).
      y_.entries(task, "task", {"states", "start", "terminal", "edges", "tolerance", "corridors", "horizon"});
      read_population_world(y_, world, task, model_);
    } else if (kind == "task-graph") {
      y_.entries(world, "world", {"kind", "unlisted", "states", "actions"});
      y_.entries(task, "task", {"start", "terminal", "edges", "horizon"});
      declare_states(world, task);
      read_world(world);
    } else {
      y_.fail(world["kind"], "world.kind must be 'task-graph' (the default) or 'population', got '" + kind + "'");
    }
    read_task(task);
    if (YAML::Node horizon = task["horizon"]) {
      model_.horizon = static_cast<long>(y_.integer(horizon, "task.horizon (rounds)", 1, 1000000000));
      model_.horizon_loc = y_.loc(horizon);
    }
    if (YAML::Node controller = root["controller"]) read_controller(controller);

    validate_model(model_, result_.warnings);
    validate_parameter_ranges(model_, result_.warnings);
    result_.model = std::move(model_);
    return std::move(result_);
  }

private:
  // ---- names ----------------------------------------------------------------------------------

  std::string name(const YAML::Node& n, NameKind kind, const std::string& what) {
    std::string text = y_.scalar(n, what);
    std::string why;
    auto out = normalize_name(text, kind, &why);
    if (!out) y_.fail(n, what + " '" + text + "' is not a valid name: " + why);
    return *out;
  }

  std::string state_name(const YAML::Node& n, const std::string& what) {
    std::string s = name(n, NameKind::Bare, what);
    if (s == "fail" || s == "stay") y_.fail(n, "'" + s + "' is reserved (an outcome) and cannot name a task state");
    return s;
  }

  StateId known_state(const YAML::Node& n, const std::string& what) {
    std::string s = state_name(n, what);
    auto id = model_.world.states.find(s);
    if (!id)
      y_.fail(n, "unknown task state '" + s + "' in " + what +
                     (model_.population ? " (task states are the keys of task.states)" : " (task states are the keys of world.states and the states in task.terminal)"));
    return *id;
  }

  ObsId observation(const YAML::Node& n, const std::string& what) {
    return model_.world.observations.intern(name(n, NameKind::ObservationOrAction, what));
  }
  ActionId action(const YAML::Node& n, const std::string& what) { return intern_action(name(n, NameKind::ObservationOrAction, what)); }
  ActionId intern_action(const std::string& a) {
    ActionId id = model_.world.actions.intern(a);
    if (static_cast<std::size_t>(id) >= model_.world.action_specs.size()) model_.world.action_specs.resize(static_cast<std::size_t>(id) + 1);
    return id;
  }

  // ---- parameters -------------------------------------------------------------------------------

  // parameters: {NAME: VALUE} or {NAME: {value: VALUE, range: [LOW, HIGH]}}; values exact.
  mpq_class number(const YAML::Node& n, const std::string& what) {
    std::string text = y_.scalar(n, what);
    std::string why;
    auto p = Probability::parse(text, &why);
    if (!p) y_.fail(n, what + " must be a number such as 0.115 or 1/6, got '" + text + "': " + why);
    return p->exact();
  }

  void read_parameters(const YAML::Node& node) {
    if (node.IsNull()) return;
    std::vector<std::string> names;
    for (auto& [key, value] : y_.entries(node, "parameters")) {
      Parameter p;
      p.name = y_.scalar(key, "a parameter name");
      p.loc = y_.loc(key);
      // The names an Expression can spell: a letter or '_', then letters, digits and '_'.
      if (p.name.empty() || std::isdigit(static_cast<unsigned char>(p.name[0])) ||
          p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos)
        y_.fail(key, "parameter name '" + p.name + "' must be a letter or '_' followed by letters, digits and '_'");
      const std::string what = "parameters." + p.name;
      if (value.IsMap()) {
        y_.entries(value, what, {"value", "range"});
        p.nominal = number(y_.required(value, "value", what), what + ".value");
        if (YAML::Node range = value["range"]) {
          auto ends = y_.items(range, what + ".range");
          if (ends.size() != 2) y_.fail(range, what + ".range must be a pair [LOW, HIGH], got " + std::to_string(ends.size()) + " items");
          p.low = number(ends[0], what + ".range low");
          p.high = number(ends[1], what + ".range high");
          if (*p.low > *p.high) y_.fail(range, what + ".range [" + exact_text(*p.low) + ", " + exact_text(*p.high) + "] is empty: LOW must not exceed HIGH");
          if (p.nominal < *p.low || p.nominal > *p.high)
            y_.fail(value["value"], what + ".value " + exact_text(p.nominal) + " lies outside its range [" + exact_text(*p.low) + ", " + exact_text(*p.high) + "]");
        }
      } else {
        p.nominal = number(value, what);
      }
      p.value = p.nominal;
      names.push_back(p.name);
      model_.parameters.push_back(std::move(p));
    }
    y_.set_parameters(names, nominal_point(model_));
  }

  // ---- world and task ---------------------------------------------------------------------------

  // V_T = the keys of world.states, then task.terminal: both must be known before outcomes resolve.
  void declare_states(const YAML::Node& world, const YAML::Node& task) {
    YAML::Node states = y_.required(world, "states", "world");
    for (auto& [key, value] : y_.entries(states, "world.states")) {
      std::string s = state_name(key, "a state of world.states");
      model_.world.states.intern(s);
      model_.world.state_loc.push_back(y_.loc(key));
      (void)value;
    }
    if (model_.world.states.size() == 0) y_.fail(states, "world.states is empty; the start state at least must be listed");
    first_terminal_ = model_.world.states.size();
    YAML::Node terminal = y_.required(task, "terminal", "task");
    auto list = y_.items(terminal, "task.terminal");
    if (list.empty()) y_.fail(terminal, "task.terminal is empty; a task needs at least one terminal state");
    for (const auto& t : list) {
      std::string s = state_name(t, "a state of task.terminal");
      auto existing = model_.world.states.find(s);
      if (existing && *existing < first_terminal_)
        y_.fail(t, "terminal state '" + s + "' must not be listed in world.states: the trial ends when it is reached, so it has no observations or actions");
      if (existing) y_.fail(t, "terminal state '" + s + "' is listed twice in task.terminal");
      StateId id = model_.world.states.intern(s);
      model_.world.state_loc.push_back(y_.loc(t));
      model_.task.terminals.push_back(id);
    }
  }

  void read_world(const YAML::Node& world) {
    World& w = model_.world;
    if (YAML::Node unlisted = world["unlisted"]) {
      std::string u = y_.scalar(unlisted, "world.unlisted");
      if (u == "fail") w.P.unlisted = UnlistedPolicy::Fail;
      else if (u == "stay") w.P.unlisted = UnlistedPolicy::Stay;
      else y_.fail(unlisted, "world.unlisted must be 'fail' or 'stay', got '" + u + "'");
    }
    int n = w.states.size();
    w.O.by_state.assign(static_cast<std::size_t>(n), {});
    w.P.by_state.assign(static_cast<std::size_t>(n), {});

    // world.actions first, so that action ids follow their declaration when there is one.
    if (YAML::Node actions = world["actions"]) {
      for (auto& [key, value] : y_.entries(actions, "world.actions")) {
        ActionId a = action(key, "an action of world.actions");
        std::string what = "world.actions." + w.actions.name(a);
        y_.entries(value, what, {"trigger"});
        YAML::Node trig = y_.required(value, "trigger", what);
        w.action_specs[static_cast<std::size_t>(a)].trigger = observation(trig, what + ".trigger");
        w.action_specs[static_cast<std::size_t>(a)].loc = y_.loc(key);
      }
    }

    YAML::Node states = world["states"];
    for (auto& [key, value] : y_.entries(states, "world.states")) {
      StateId s = *w.states.find(key.Scalar());
      const std::string& sname = w.states.name(s);
      std::string what = "world.states." + sname;
      if (value.IsNull()) y_.fail(value, what + " is empty; expected 'observe:' (and 'act:')");
      y_.entries(value, what, {"observe", "act"});
      YAML::Node observe = y_.required(value, "observe", what);
      if (!observe.IsNull()) {
        for (auto& [okey, oval] : y_.entries(observe, what + ".observe")) {
          ObsId x = observation(okey, "an observation of " + what + ".observe");
          Probability p = y_.probability(oval, "O(" + sname + ", " + w.observations.name(x) + ")");
          w.O.by_state[static_cast<std::size_t>(s)].push_back({x, p, y_.loc(okey)});
        }
      }
      YAML::Node act = value["act"];
      if (act && !act.IsNull()) {
        for (auto& [akey, aval] : y_.entries(act, what + ".act")) {
          ActionId a = action(akey, "an action of " + what + ".act");
          std::string awhat = "P(" + sname + ", " + w.actions.name(a) + ", .)";
          ActionEffect effect;
          effect.action = a;
          effect.loc = y_.loc(akey);
          if (aval.IsNull()) y_.fail(aval, awhat + " is empty; expected outcomes such as {S1: 0.9, fail: 0.1}");
          for (auto& [tkey, tval] : y_.entries(aval, awhat)) {
            Outcome o;
            std::string t = name(tkey, NameKind::Bare, "an outcome of " + awhat);
            if (t == "fail") o.kind = Outcome::Kind::Fail;
            else if (t == "stay") o.kind = Outcome::Kind::Stay;
            else {
              auto id = w.states.find(t);
              if (!id) y_.fail(tkey, "unknown task state '" + t + "' as an outcome of " + awhat + " (expected a task state, fail or stay)");
              o.kind = Outcome::Kind::Task;
              o.target = *id;
            }
            o.p = y_.probability(tval, "the probability of outcome " + t + " in " + awhat);
            o.loc = y_.loc(tkey);
            effect.outcomes.push_back(o);
          }
          w.P.by_state[static_cast<std::size_t>(s)].push_back(std::move(effect));
        }
      }
    }
  }

  void read_task(const YAML::Node& task) {
    TaskDag& t = model_.task;
    YAML::Node start = y_.required(task, "start", "task");
    t.start = known_state(start, "task.start");
    if (std::find(t.terminals.begin(), t.terminals.end(), t.start) != t.terminals.end())
      y_.fail(start, "task.start '" + model_.state_name(t.start) + "' is a terminal state: the task would be complete before it starts");
    start_loc_ = y_.loc(start);
    YAML::Node edges = y_.required(task, "edges", "task");
    std::unordered_map<std::uint64_t, std::size_t> seen;  // (from, to) -> index in t.edges
    for (const auto& e : y_.items(edges, "task.edges")) {
      auto pair = y_.items(e, "an edge of task.edges");
      if (pair.size() != 2) y_.fail(e, "an edge of task.edges must be a pair [from, to], got " + std::to_string(pair.size()) + " items");
      TaskEdge edge;
      edge.from = known_state(pair[0], "task.edges");
      edge.to = known_state(pair[1], "task.edges");
      edge.loc = y_.loc(e);
      // A hash of the pairs seen, not a scan of every earlier edge: tasks may have many thousands.
      const auto key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(edge.from)) << 32) | static_cast<std::uint32_t>(edge.to);
      auto [first, fresh] = seen.emplace(key, t.edges.size());
      if (!fresh)
        y_.fail(e, "duplicate task edge [" + model_.state_name(edge.from) + ", " + model_.state_name(edge.to) + "] (first at line " +
                       std::to_string(t.edges[first->second].loc.line) + ")");
      t.edges.push_back(edge);
    }
    t.finalize(model_.world.states.size());
  }

  // ---- controller -------------------------------------------------------------------------------

  IStateId istate(Controller& c, const std::string& text, bool star_ok, const YAML::Node& at, const std::string& what) {
    if (text == "*") {
      if (!star_ok) y_.fail(at, what + " cannot be '*'");
      return kAnyIState;
    }
    std::string why;
    auto n = normalize_name(text, NameKind::Bare, &why);
    if (!n) y_.fail(at, what + " '" + text + "' is not a valid internal state name: " + why);
    return c.istates.intern(*n);
  }

  MessageId message(Controller& c, const std::string& text, const YAML::Node& at, const std::string& what) {
    std::string why;
    auto n = normalize_name(text, NameKind::Bare, &why);
    if (!n) y_.fail(at, what + " '" + text + "' is not a valid message name: " + why);
    MessageId id = c.messages.intern(*n);
    if (c.messages.size() > kMaxMessages)
      y_.fail(at, "more than " + std::to_string(kMaxMessages) + " distinct messages; mrsc supports at most " + std::to_string(kMaxMessages));
    return id;
  }

  ObsId obs_text(const std::string& text, const YAML::Node& at, const std::string& what) {
    std::string why;
    auto n = normalize_name(text, NameKind::ObservationOrAction, &why);
    if (!n) y_.fail(at, what + " '" + text + "' is not a valid observation name: " + why);
    return model_.world.observations.intern(*n);
  }
  ActionId action_text(const std::string& text, const YAML::Node& at, const std::string& what) {
    std::string why;
    auto n = normalize_name(text, NameKind::ObservationOrAction, &why);
    if (!n) y_.fail(at, what + " '" + text + "' is not a valid action name: " + why);
    return intern_action(*n);
  }

  Probability prob_text(const std::optional<std::string>& text, const YAML::Node& at, const std::string& what) {
    if (!text) return Probability::one();
    std::string why;
    auto p = y_.parse_probability(*text, &why);
    if (!p) y_.fail(at, "the probability of " + what + " must be a number in [0, 1], got '" + *text + "': " + why);
    if (sgn(p->exact()) < 0 || p->exact() > 1) y_.fail(at, "the probability of " + what + " must be in [0, 1], got " + yaml::Context::shown(*text, *p));
    return *p;
  }

  // Where a syntax error in rule text points: the scalar's position plus the offset into the text.
  SourceLoc text_loc(const YAML::Node& n, std::size_t offset) {
    SourceLoc l = y_.loc(n);
    const std::string& s = n.Scalar();
    if (l.known() && s.find('\n') == std::string::npos) l.column += static_cast<int>(offset) + (yaml::Context::quoted(n) ? 1 : 0);
    return l;
  }
  [[noreturn]] void syntax_error(const YAML::Node& n, const RuleSyntaxError& e, const std::string& kind) {
    const std::string& s = n.Scalar();
    std::string shown = s.substr(0, e.offset) + " <here> " + s.substr(std::min(e.offset, s.size()));
    throw InputError(text_loc(n, e.offset), "malformed " + kind + " rule \"" + s + "\": " + e.message +
                                                " at column " + std::to_string(e.offset + 1) + " of the rule: \"" + shown + "\"");
  }

  static std::optional<std::string> opt_scalar(const YAML::Node& map, const char* key) {
    YAML::Node v = map[key];
    if (!v) return std::nullopt;
    return v.IsScalar() ? std::optional<std::string>(v.Scalar()) : std::optional<std::string>("");
  }

  void read_controller(const YAML::Node& node) {
    Controller c;
    c.loc = y_.loc(node);
    if (node.IsNull()) y_.fail(node, "controller is empty; remove it or give rules");
    y_.entries(node, "controller", {"class", "initial", "istate", "comm", "act"});
    if (YAML::Node cls = node["class"]) {
      std::string text = y_.scalar(cls, "controller.class");
      auto parsed = ControllerClass::parse(text);
      if (!parsed) y_.fail(cls, "controller.class '" + text + "' is not a class of Section 3.5; expected DAct|PAct-IS|NoIS-Comm|NoComm, e.g. DAct-IS-NoComm");
      c.declared = parsed;
      c.declared_loc = y_.loc(cls);
    }
    std::string initial = "m0";
    YAML::Node init_node = node["initial"];
    if (init_node) initial = y_.scalar(init_node, "controller.initial");
    c.initial = istate(c, initial, false, init_node ? init_node : node, "controller.initial");

    if (YAML::Node list = node["istate"]) read_istate(c, list);
    if (YAML::Node list = node["comm"]) read_comm(c, list);
    if (YAML::Node list = node["act"]) read_act(c, list);
    model_.controller = std::move(c);
  }

  std::vector<YAML::Node> rule_items(const YAML::Node& list, const std::string& what) {
    if (list.IsNull()) return {};
    return y_.items(list, what);
  }

  void read_istate(Controller& c, const YAML::Node& list) {
    int index = 0;
    for (const auto& item : rule_items(list, "controller.istate")) {
      ++index;
      std::string what = "IState rule " + std::to_string(index);
      IStateRule r;
      r.loc = y_.loc(item);
      if (item.IsScalar()) {
        RuleSyntaxError err;
        auto t = parse_istate_rule(item.Scalar(), &err);
        if (!t) syntax_error(item, err, "IState");
        r.in = istate(c, t->in, true, item, what + ": the internal state");
        r.on = obs_text(t->on, item, what + ": the observation");
        r.to = istate(c, t->to, false, item, what + ": the new internal state");
        r.p = prob_text(t->p, item, what);
      } else {
        y_.entries(item, what, {"in", "on", "to", "p"});
        r.in = istate(c, opt_scalar(item, "in").value_or("*"), true, item["in"] ? item["in"] : item, what + ": in");
        r.on = observation(y_.required(item, "on", what), what + ": on");
        r.to = istate(c, y_.scalar(y_.required(item, "to", what), what + ": to"), false, item["to"], what + ": to");
        r.p = item["p"] ? y_.probability(item["p"], "the probability of " + what) : Probability::one();
      }
      c.istate.push_back(r);
    }
  }

  void read_comm(Controller& c, const YAML::Node& list) {
    int index = 0;
    for (const auto& item : rule_items(list, "controller.comm")) {
      ++index;
      std::string what = "Comm rule " + std::to_string(index);
      CommRule r;
      r.loc = y_.loc(item);
      if (item.IsScalar()) {
        RuleSyntaxError err;
        auto t = parse_comm_rule(item.Scalar(), &err);
        if (!t) syntax_error(item, err, "Comm");
        r.on = obs_text(t->on, item, what + ": the observation");
        r.send = message(c, t->send, item, what + ": the message");
        r.p = prob_text(t->p, item, what);
      } else {
        y_.entries(item, what, {"on", "send", "p"});
        r.on = observation(y_.required(item, "on", what), what + ": on");
        YAML::Node send = y_.required(item, "send", what);
        r.send = message(c, y_.scalar(send, what + ": send"), send, what + ": send");
        r.p = item["p"] ? y_.probability(item["p"], "the probability of " + what) : Probability::one();
      }
      c.comm.push_back(r);
    }
  }

  void set_needs(Controller& c, ActRule& r, const std::vector<std::string>& names, const YAML::Node& at, const std::string& what) {
    for (const auto& m : names) {
      MessageId id = message(c, m, at, what + ": a required message");
      for (MessageId prev : r.needs)
        if (prev == id) y_.fail(at, what + " lists message '" + c.messages.name(id) + "' twice");
      r.needs.push_back(id);
    }
    std::sort(r.needs.begin(), r.needs.end());
  }

  void read_act(Controller& c, const YAML::Node& list) {
    int index = 0;
    for (const auto& item : rule_items(list, "controller.act")) {
      ++index;
      std::string what = "Act rule " + std::to_string(index);
      ActRule r;
      r.loc = y_.loc(item);
      if (item.IsScalar()) {
        RuleSyntaxError err;
        auto t = parse_act_rule(item.Scalar(), &err);
        if (!t) syntax_error(item, err, "Act");
        r.on = obs_text(t->on, item, what + ": the observation");
        r.in = istate(c, t->in, true, item, what + ": the internal state");
        set_needs(c, r, t->needs, item, what);
        r.action = action_text(t->action, item, what + ": the action");
        r.p = prob_text(t->p, item, what);
      } else {
        y_.entries(item, what, {"on", "in", "needs", "do", "p"});
        r.on = observation(y_.required(item, "on", what), what + ": on");
        r.in = istate(c, opt_scalar(item, "in").value_or("*"), true, item["in"] ? item["in"] : item, what + ": in");
        if (YAML::Node needs = item["needs"]) {
          std::vector<std::string> names;
          if (!needs.IsNull())
            for (const auto& m : y_.items(needs, what + ": needs")) names.push_back(y_.scalar(m, what + ": a message of needs"));
          set_needs(c, r, names, needs, what);
        }
        r.action = action(y_.required(item, "do", what), what + ": do");
        r.p = item["p"] ? y_.probability(item["p"], "the probability of " + what) : Probability::one();
      }
      c.act.push_back(r);
    }
  }

  yaml::Context y_;
  Model model_;
  ReadResult result_;
  StateId first_terminal_ = 0;
  SourceLoc start_loc_;
};

}  // namespace

ReadResult read_model_string(const std::string& yaml_text, const std::string& file) {
  YAML::Node root = yaml::load(yaml_text, file);
  try {
    return Reader(file).read(root);
  } catch (const YAML::Exception& e) {
    // Defensive: the reader checks node kinds before converting, so this should not happen.
    throw InputError(SourceLoc{file, e.mark.line + 1, e.mark.column + 1}, std::string("malformed model: ") + e.msg);
  }
}

ReadResult read_model_file(const std::string& path, std::uint64_t max_bytes) {
  return read_model_string(read_input_file(path, max_bytes), path);
}

}  // namespace mrsc
