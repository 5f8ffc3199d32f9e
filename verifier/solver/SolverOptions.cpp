// The names of the solver backends on the command line, in both directions.
// See SolverOptions.hpp.
#include "mrsc/verifier/solver/SolverOptions.hpp"

#include "mrsc/model/Errors.hpp"

#include <array>

namespace mrsc::solver {

namespace {
constexpr std::array kAllKinds{SolverKind::Topological, SolverKind::Lu, SolverKind::Iterative,
                               SolverKind::Rational};
}

std::string_view to_string(SolverKind kind) {
  switch (kind) {
    case SolverKind::Topological: return "topological";
    case SolverKind::Lu: return "lu";
    case SolverKind::Iterative: return "iterative";
    case SolverKind::Rational: return "rational";
  }
  return "unknown";
}

std::optional<SolverKind> try_parse_solver_kind(std::string_view name) {
  for (SolverKind kind : kAllKinds)
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

SolverKind parse_solver_kind(std::string_view name) {
  if (auto kind = try_parse_solver_kind(name)) return *kind;
  throw InputError("unknown solver '" + std::string(name) + "' (expected one of: " + solver_kind_names() +
                   ")");
}

std::string solver_kind_names() {
  std::string names;
  for (SolverKind kind : kAllKinds) {
    if (!names.empty()) names += ", ";
    names += to_string(kind);
  }
  return names;
}

}  // namespace mrsc::solver
