// Finds the probabilities that doubles cannot hold (model/Underflow.hpp): Probability keeps the exact
// rational, so a positive value whose double is below DBL_MIN is known to be misrepresented.
#include "mrsc/model/Underflow.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace mrsc {
namespace {

bool tiny(const Probability& p) { return !p.is_zero() && std::fabs(p.value()) < DBL_MIN; }

// A short text of a rational too small for a double: "1e-400" when it is a power of ten, else p/q
// in scientific form ("about 3.3e-401").
std::string tiny_text(const Probability& p) {
  const std::string exact = p.text();
  if (exact.size() <= 24) return exact;
  // 1/10^k, the common case (a literal such as 1e-400): say it exactly.
  const std::string den_text = p.exact().get_den().get_str();
  if (p.exact().get_num() == 1 && den_text[0] == '1' && den_text.find_first_not_of('0', 1) == std::string::npos)
    return "1e-" + std::to_string(den_text.size() - 1);
  // log10 from the sizes of numerator and denominator.
  const mpz_class& num = p.exact().get_num();
  const mpz_class& den = p.exact().get_den();
  long e = 0;
  const double dn = mpz_get_d_2exp(&e, num.get_mpz_t());
  long f = 0;
  const double dd = mpz_get_d_2exp(&f, den.get_mpz_t());
  const double log10v = std::log10(dn / dd) + static_cast<double>(e - f) * std::log10(2.0);
  const double exponent = std::floor(log10v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "about %.3ge%+.0f", std::pow(10.0, log10v - exponent), exponent);
  return buf;
}

}  // namespace

std::string TinyProbability::str() const {
  return loc.str() + ": " + what + " = " + text + " is below the smallest normal double (2.2e-308)";
}

std::optional<TinyProbability> first_tiny_probability(const Model& model) {
  auto found = [](const SourceLoc& loc, std::string what, const Probability& p) {
    return TinyProbability{loc, std::move(what), tiny_text(p)};
  };
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    for (const auto& w : model.world.O.of(s))
      if (tiny(w.p)) return found(w.loc, "O(" + model.state_name(s) + ", " + model.obs_name(w.obs) + ")", w.p);
  }
  for (StateId s = 0; s < model.state_count(); ++s) {
    if (model.task.is_terminal(s)) continue;
    for (const auto& e : model.world.P.by_state[static_cast<std::size_t>(s)])
      for (const auto& o : e.outcomes)
        if (tiny(o.p)) {
          const std::string target = o.kind == Outcome::Kind::Fail ? "fail" : o.kind == Outcome::Kind::Stay ? "stay" : model.state_name(o.target);
          return found(o.loc, "P(" + model.state_name(s) + ", " + model.action_name(e.action) + ", " + target + ")", o.p);
        }
  }
  if (!model.controller) return std::nullopt;
  const Controller& c = *model.controller;
  for (std::size_t k = 0; k < c.istate.size(); ++k)
    if (tiny(c.istate[k].p)) return found(c.istate[k].loc, "the probability of IState rule " + std::to_string(k + 1), c.istate[k].p);
  for (std::size_t k = 0; k < c.comm.size(); ++k)
    if (tiny(c.comm[k].p)) return found(c.comm[k].loc, "the probability of Comm rule " + std::to_string(k + 1), c.comm[k].p);
  for (std::size_t k = 0; k < c.act.size(); ++k)
    if (tiny(c.act[k].p)) return found(c.act[k].loc, "the probability of Act rule " + std::to_string(k + 1), c.act[k].p);
  return std::nullopt;
}

}  // namespace mrsc
