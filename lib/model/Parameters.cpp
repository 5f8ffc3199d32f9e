// Moving a model between parameter points (see Parameters.hpp). Every engine reads Probability's
// exact/double value, so re-evaluating the expressions here is all a new point needs.
#include "mrsc/model/Parameters.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Expression.hpp"

#include <algorithm>
#include <stdexcept>

namespace mrsc {

std::vector<std::string> parameter_names(const Model& m) {
  std::vector<std::string> out;
  out.reserve(m.parameters.size());
  for (const auto& p : m.parameters) out.push_back(p.name);
  return out;
}

std::optional<int> find_parameter(const Model& m, std::string_view name) {
  for (std::size_t i = 0; i < m.parameters.size(); ++i)
    if (m.parameters[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::vector<mpq_class> nominal_point(const Model& m) {
  std::vector<mpq_class> out;
  out.reserve(m.parameters.size());
  for (const auto& p : m.parameters) out.push_back(p.nominal);
  return out;
}

std::vector<mpq_class> current_point(const Model& m) {
  std::vector<mpq_class> out;
  out.reserve(m.parameters.size());
  for (const auto& p : m.parameters) out.push_back(p.value);
  return out;
}

void set_parameter_values(Model& m, const std::vector<mpq_class>& point) {
  if (point.size() != m.parameters.size())
    throw std::invalid_argument("set_parameter_values: " + std::to_string(point.size()) + " values for " +
                                std::to_string(m.parameters.size()) + " parameters");
  for (std::size_t i = 0; i < point.size(); ++i) m.parameters[i].value = point[i];
  for_each_probability(m, [&](Probability& p) {
    const Expression* e = p.expression();
    if (!e) return;
    try {
      p.set_value(e->evaluate(point));
    } catch (const std::domain_error&) {
      throw InputError("the probability '" + e->text() + "' divides by zero at this parameter point");
    }
  });
}

bool uses_parameters(const Model& m) {
  bool any = false;
  for_each_probability(m, [&](const Probability& p) { any = any || (p.expression() && !p.expression()->is_constant()); });
  return any;
}

}  // namespace mrsc
