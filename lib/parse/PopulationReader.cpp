// The population-world part of the mrsc/1 reader: names and numbers checked here, with file:line
// errors; what depends on N (targets reachable, view size) is checked when the world is built.
#include "mrsc/parse/PopulationReader.hpp"

#include "mrsc/parse/RuleText.hpp"

#include <algorithm>
#include <cctype>

namespace mrsc {

std::optional<mpq_class> parse_share(std::string_view text, std::string* why) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  bool percent = !text.empty() && text.back() == '%';
  if (percent) text.remove_suffix(1);
  std::string inner_why;
  auto p = Probability::parse(text, &inner_why);  // exact decimals and fractions
  if (!p) {
    if (why) *why = "expected a share such as 30% or 1/3";
    return std::nullopt;
  }
  mpq_class v = p->exact();
  if (percent) v /= 100;
  v.canonicalize();
  if (sgn(v) < 0 || v > 1) {
    if (why) *why = "a share must lie between 0% and 100%";
    return std::nullopt;
  }
  return v;
}

namespace {

class PopulationReader {
public:
  PopulationReader(const yaml::Context& y, Model& model) : y_(y), m_(model), p_(model.population.emplace()) {}

  void read(const YAML::Node& world, const YAML::Node& task) {
    y_.entries(world, "world", {"kind", "roles", "initial", "view", "misperceive", "observations", "actions"});
    read_roles(y_.required(world, "roles", "world"));
    declare_states(task);
    read_view(y_.required(world, "view", "world"));
    if (YAML::Node mis = world["misperceive"]) read_misperceive(mis);
    if (YAML::Node actions = world["actions"]) read_actions(actions);
    read_observations(y_.required(world, "observations", "world"));
    read_targets(task);
    if (YAML::Node initial = world["initial"]) p_.initial = allocation(initial, "world.initial");
    if (YAML::Node tol = task["tolerance"]) {
      std::string why;
      auto v = parse_share(y_.scalar(tol, "task.tolerance"), &why);
      if (!v) y_.fail(tol, "task.tolerance: " + why);
      p_.tolerance = *v;
      p_.tolerance_loc = y_.loc(tol);
    }
    if (YAML::Node corridors = task["corridors"]) read_corridors(corridors);
  }

private:
  std::string name(const YAML::Node& n, NameKind kind, const std::string& what) {
    std::string text = y_.scalar(n, what);
    std::string why;
    auto out = normalize_name(text, kind, &why);
    if (!out) y_.fail(n, what + " '" + text + "' is not a valid name: " + why);
    return *out;
  }

  int role(const YAML::Node& n, const std::string& what) {
    std::string r = name(n, NameKind::Bare, what);
    auto id = p_.roles.find(r);
    if (!id) y_.fail(n, "unknown role '" + r + "' in " + what + " (the roles are those of world.roles)");
    return *id;
  }

  void read_roles(const YAML::Node& list) {
    p_.roles_loc = y_.loc(list);
    for (const auto& item : y_.items(list, "world.roles")) {
      std::string r = name(item, NameKind::Bare, "a role of world.roles");
      if (p_.roles.find(r)) y_.fail(item, "role '" + r + "' is listed twice in world.roles");
      p_.roles.intern(r);
    }
    if (p_.roles.size() == 0) y_.fail(list, "world.roles is empty; a population world needs at least one role");
    if (p_.roles.size() > 64) y_.fail(list, "world.roles has " + std::to_string(p_.roles.size()) + " roles; at most 64 are supported");
  }

  // V_T = the keys of task.states; task.terminal names some of them.
  void declare_states(const YAML::Node& task) {
    YAML::Node states = y_.required(task, "states", "task (a population world lists every task state's allocation there)");
    for (auto& [key, value] : y_.entries(states, "task.states")) {
      std::string s = name(key, NameKind::Bare, "a state of task.states");
      if (s == "fail" || s == "stay") y_.fail(key, "'" + s + "' is reserved (an outcome) and cannot name a task state");
      m_.world.states.intern(s);
      m_.world.state_loc.push_back(y_.loc(key));
      (void)value;
    }
    if (m_.world.states.size() == 0) y_.fail(states, "task.states is empty; a task needs a start and a terminal state");
    YAML::Node terminal = y_.required(task, "terminal", "task");
    auto list = y_.items(terminal, "task.terminal");
    if (list.empty()) y_.fail(terminal, "task.terminal is empty; a task needs at least one terminal state");
    for (const auto& t : list) {
      std::string s = name(t, NameKind::Bare, "a state of task.terminal");
      auto id = m_.world.states.find(s);
      if (!id) y_.fail(t, "terminal state '" + s + "' is not a state of task.states");
      if (std::find(m_.task.terminals.begin(), m_.task.terminals.end(), *id) != m_.task.terminals.end())
        y_.fail(t, "terminal state '" + s + "' is listed twice in task.terminal");
      m_.task.terminals.push_back(*id);
    }
    const auto n = static_cast<std::size_t>(m_.world.states.size());
    m_.world.O.by_state.assign(n, {});
    m_.world.P.by_state.assign(n, {});
  }

  void read_view(const YAML::Node& view) {
    p_.view_loc = y_.loc(view);
    y_.entries(view, "world.view", {"others", "self"});
    p_.view_others = static_cast<int>(y_.integer(y_.required(view, "others", "world.view"), "world.view.others", 0, 1000000));
    if (YAML::Node self = view["self"]) {
      std::string v = y_.scalar(self, "world.view.self");
      if (v == "true") p_.view_self = true;
      else if (v == "false") p_.view_self = false;
      else y_.fail(self, "world.view.self must be true or false, got '" + v + "'");
    }
    if (p_.view_others == 0 && !p_.view_self)
      y_.fail(view, "world.view sees no robot at all (others: 0 and self: false): shares seen would be undefined");
  }

  void read_misperceive(const YAML::Node& node) {
    const auto R = static_cast<std::size_t>(p_.roles.size());
    p_.misperceive.assign(R, std::vector<Probability>(R, Probability::zero()));
    p_.misperceive_loc = y_.loc(node);
    for (auto& [key, value] : y_.entries(node, "world.misperceive")) {
      const int from = role(key, "world.misperceive");
      mpq_class sum = 0;
      for (auto& [k2, v2] : y_.entries(value, "world.misperceive." + p_.roles.name(from))) {
        const int to = role(k2, "world.misperceive." + p_.roles.name(from));
        if (to == from) y_.fail(k2, "world.misperceive." + p_.roles.name(from) + " reads a robot as its own role; list only the other roles it is mistaken for");
        Probability q = y_.probability(v2, "the probability of reading " + p_.roles.name(from) + " as " + p_.roles.name(to));
        p_.misperceive[static_cast<std::size_t>(from)][static_cast<std::size_t>(to)] = q;
        sum += q.exact();
      }
      if (sum > 1) y_.fail(value, "world.misperceive." + p_.roles.name(from) + " sums to " + exact_text(sum) + ", more than 1");
    }
  }

  void read_actions(const YAML::Node& node) {
    for (auto& [key, value] : y_.entries(node, "world.actions")) {
      std::string a = name(key, NameKind::ObservationOrAction, "an action of world.actions");
      const ActionId id = m_.world.actions.intern(a);
      if (static_cast<std::size_t>(id) >= m_.world.action_specs.size()) m_.world.action_specs.resize(static_cast<std::size_t>(id) + 1);
      if (static_cast<std::size_t>(id) >= p_.switches.size()) p_.switches.resize(static_cast<std::size_t>(id) + 1);
      const std::string what = "world.actions." + a;
      y_.entries(value, what, {"switch", "p"});
      RoleSwitch sw;
      sw.role = role(y_.required(value, "switch", what), what + ".switch");
      if (YAML::Node p = value["p"]) sw.p = y_.probability(p, what + ".p (the probability that the switch takes effect)");
      sw.loc = y_.loc(key);
      p_.switches[static_cast<std::size_t>(id)] = sw;
      m_.world.action_specs[static_cast<std::size_t>(id)].loc = sw.loc;
    }
  }

  ShareCondition condition(const YAML::Node& key, const YAML::Node& value, const std::string& what) {
    ShareCondition c;
    c.role = role(key, what);
    c.loc = y_.loc(value);
    std::string text = y_.scalar(value, what + "." + p_.roles.name(c.role));
    std::string_view t = text;
    while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
    struct Op {
      const char* text;
      ShareCondition::Op op;
    };
    static const Op ops[] = {{"<=", ShareCondition::Op::LessEqual}, {">=", ShareCondition::Op::GreaterEqual}, {"!=", ShareCondition::Op::NotEqual},
                             {"<", ShareCondition::Op::Less},       {">", ShareCondition::Op::Greater},       {"=", ShareCondition::Op::Equal}};
    bool found = false;
    for (const auto& o : ops)
      if (t.substr(0, std::char_traits<char>::length(o.text)) == o.text) {
        c.op = o.op;
        t.remove_prefix(std::char_traits<char>::length(o.text));
        found = true;
        break;
      }
    if (!found)
      y_.fail(value, what + "." + p_.roles.name(c.role) + " must be a comparison such as \"< 30%\", \">= 1/3\" or \"= 0%\", got '" + text + "'");
    std::string why;
    auto v = parse_share(t, &why);
    if (!v) y_.fail(value, what + "." + p_.roles.name(c.role) + ": '" + text + "': " + why);
    c.value = *v;
    return c;
  }

  void read_observations(const YAML::Node& node) {
    for (auto& [key, value] : y_.entries(node, "world.observations")) {
      std::string x = name(key, NameKind::ObservationOrAction, "an observation of world.observations");
      ObservationPredicate pred;
      pred.obs = m_.world.observations.intern(x);
      pred.loc = y_.loc(key);
      const std::string what = "world.observations." + x;
      if (!value.IsNull()) {
        for (auto& [k2, v2] : y_.entries(value, what)) {
          if (k2.Scalar() == "self") {
            std::vector<YAML::Node> roles = v2.IsSequence() ? y_.items(v2, what + ".self") : std::vector<YAML::Node>{v2};
            for (const auto& r : roles) pred.self.push_back(role(r, what + ".self"));
            continue;
          }
          pred.conditions.push_back(condition(k2, v2, what));
        }
      }
      p_.observations.push_back(std::move(pred));
    }
    if (p_.observations.empty()) y_.fail(node, "world.observations is empty; robots would never observe anything");
  }

  Allocation allocation(const YAML::Node& node, const std::string& what) {
    Allocation a;
    a.loc = y_.loc(node);
    a.share.assign(static_cast<std::size_t>(p_.roles.size()), mpq_class(0));
    bool shares = false, counts = false;
    long total = 0;
    mpq_class sum = 0;
    for (auto& [key, value] : y_.entries(node, what)) {
      const int r = role(key, what);
      std::string text = y_.scalar(value, what + "." + p_.roles.name(r));
      if (!text.empty() && text.back() == '%') {
        shares = true;
        std::string why;
        auto v = parse_share(text, &why);
        if (!v) y_.fail(value, what + "." + p_.roles.name(r) + ": '" + text + "': " + why);
        a.share[static_cast<std::size_t>(r)] = *v;
        sum += *v;
      } else {
        counts = true;
        const long c = static_cast<long>(y_.integer(value, what + "." + p_.roles.name(r) + " (a count of robots, or a share such as 30%)", 0, m_.robots));
        a.share[static_cast<std::size_t>(r)] = mpq_class(c, 1);
        total += c;
      }
    }
    if (shares && counts) y_.fail(node, what + " mixes shares (70%) and counts (7); write one or the other");
    if (counts) {
      if (total != m_.robots)
        y_.fail(node, what + " counts " + std::to_string(total) + " robots, but the model has " + std::to_string(m_.robots) +
                          " (write shares such as 70% to make it independent of N)");
      for (auto& s : a.share) {
        s /= m_.robots;
        s.canonicalize();
      }
      a.counts_for = m_.robots;
    } else if (sum != 1) {
      y_.fail(node, what + " sums to " + exact_text(sum * 100) + "%, not 100%");
    }
    return a;
  }

  void read_targets(const YAML::Node& task) {
    YAML::Node states = task["states"];
    for (auto& [key, value] : y_.entries(states, "task.states")) {
      (void)key;
      const std::string what = "task.states." + key.Scalar();
      if (value.IsNull()) y_.fail(value, what + " is empty; expected the allocation of the task state, e.g. {Red: 70%, Yellow: 30%}");
      p_.targets.push_back(allocation(value, what));
    }
  }

  void read_corridors(const YAML::Node& node) {
    p_.corridor.assign(static_cast<std::size_t>(m_.world.states.size()), {});
    for (auto& [key, value] : y_.entries(node, "task.corridors")) {
      std::string s = name(key, NameKind::Bare, "a state of task.corridors");
      auto id = m_.world.states.find(s);
      if (!id) y_.fail(key, "unknown task state '" + s + "' in task.corridors");
      const std::string what = "task.corridors." + s;
      auto& list = p_.corridor[static_cast<std::size_t>(*id)];
      for (auto& [k2, v2] : y_.entries(value, what)) list.push_back(condition(k2, v2, what));
      if (list.empty()) y_.fail(value, what + " is empty; give conditions such as {Red: \">= 60%\"} or leave the state out");
    }
  }

  const yaml::Context& y_;
  Model& m_;
  Population& p_;
};

}  // namespace

void read_population_world(const yaml::Context& y, const YAML::Node& world, const YAML::Node& task, Model& model) {
  PopulationReader(y, model).read(world, task);
}

}  // namespace mrsc
