// Named parameters over a whole model: visit every probability the model holds, move the model to
// another parameter point (exactly re-evaluating every expression), and name the nominal point.
#pragma once

#include "mrsc/model/Model.hpp"

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrsc {

namespace detail {
// One walk over every Probability a model holds, for Model and const Model alike. Keep this the one
// list: a new probability field in the model must be added here (the parameter code relies on it).
template <class M, class F>
void visit_probabilities(M& m, F& f) {
  for (auto& weights : m.world.O.by_state)
    for (auto& w : weights) f(w.p);
  for (auto& effects : m.world.P.by_state)
    for (auto& e : effects)
      for (auto& o : e.outcomes) f(o.p);
  if (m.controller) {
    for (auto& r : m.controller->istate) f(r.p);
    for (auto& r : m.controller->comm) f(r.p);
    for (auto& r : m.controller->act) f(r.p);
  }
  if (m.population) {
    for (auto& row : m.population->misperceive)
      for (auto& p : row) f(p);
    for (auto& s : m.population->switches)
      if (s) f(s->p);
  }
}
}  // namespace detail

// Calls f(Probability&) on every probability of the model: observation weights, action outcomes,
// IState/Comm/Act rules, the population world's misperception and role switches.
template <class F>
void for_each_probability(Model& m, F f) {
  detail::visit_probabilities(m, f);
}
template <class F>
void for_each_probability(const Model& m, F f) {
  detail::visit_probabilities(m, f);
}

// The parameter names in declaration order (a name's index is its id in an Expression).
std::vector<std::string> parameter_names(const Model& m);
// The id of a declared parameter, or nullopt.
std::optional<int> find_parameter(const Model& m, std::string_view name);

// The nominal values as the file declares them, and the current values (after set_parameter_values).
std::vector<mpq_class> nominal_point(const Model& m);
std::vector<mpq_class> current_point(const Model& m);

// Moves the model to `point` (one value per parameter): sets Parameter::value and re-evaluates every
// expression-bearing probability exactly. Throws InputError when an expression divides by zero there.
// Does not validate: the caller re-validates (ranges, sums) with validate_model / validate_parameters.
void set_parameter_values(Model& m, const std::vector<mpq_class>& point);

// Whether any probability of the model is written as an expression that uses a parameter.
bool uses_parameters(const Model& m);

}  // namespace mrsc
