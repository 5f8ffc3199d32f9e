// Builds a Model in code by names, for tests and the random generator: no YAML, no reader needed.
// Ids follow the reader's order: non-terminal states in order of first mention, then the terminals.
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mrsc::test {

// An exact probability from its text ("1/2", "0.25", "1"); throws InputError on bad text.
Probability q(std::string_view text);

class ModelBuilder {
public:
  ModelBuilder& name(std::string text);
  ModelBuilder& robots(int n);
  ModelBuilder& unlisted(UnlistedPolicy policy);
  ModelBuilder& state(const std::string& state);     // declares it, fixing its place in the id order
  ModelBuilder& start(const std::string& state);     // default: the first state mentioned
  ModelBuilder& terminal(const std::string& state);
  ModelBuilder& edge(const std::string& from, const std::string& to);
  ModelBuilder& observe(const std::string& state, const std::string& obs, const Probability& p);
  // P(state, action, target) = p, target a task state, "fail" or "stay". Outcomes of one
  // (state, action) are kept in call order; the caller makes them sum to 1.
  ModelBuilder& outcome(const std::string& state, const std::string& action, const std::string& target,
                        const Probability& p);
  // The controller; internal state "*" in rules is kAnyIState. The initial internal state is m0
  // unless initial() names another.
  ModelBuilder& initial(const std::string& istate);
  ModelBuilder& istate(const std::string& istate);   // declares it (ids: initial, then order of mention)
  ModelBuilder& istate_rule(const std::string& in, const std::string& obs, const std::string& to, const Probability& p);
  ModelBuilder& comm_rule(const std::string& obs, const std::string& message, const Probability& p);
  ModelBuilder& act_rule(const std::string& obs, const std::string& in, const std::vector<std::string>& needs,
                         const std::string& action, const Probability& p);
  // Names a message so that it exists even if no rule mentions it (ids: in order of mention).
  ModelBuilder& message(const std::string& message);

  // Throws InputError when a name is used inconsistently (an unknown start, a rule on "fail" ...).
  Model build() const;

private:
  struct Obs { std::string state, obs; Probability p; };
  struct Out { std::string state, action, target; Probability p; };
  struct IRule { std::string in, obs, to; Probability p; };
  struct CRule { std::string obs, message; Probability p; };
  struct ARule { std::string obs, in; std::vector<std::string> needs; std::string action; Probability p; };

  void mention(const std::string& state);

  std::string name_;
  int robots_ = 1;
  UnlistedPolicy unlisted_ = UnlistedPolicy::Fail;
  std::string start_, initial_ = "m0";
  std::vector<std::string> states_, terminals_, messages_, istates_;  // in order of first mention
  std::vector<std::pair<std::string, std::string>> edges_;
  std::vector<Obs> obs_;
  std::vector<Out> outcomes_;
  std::vector<IRule> istate_;
  std::vector<CRule> comm_;
  std::vector<ARule> act_;
};

}  // namespace mrsc::test
