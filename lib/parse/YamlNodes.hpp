// Strict access to yaml-cpp nodes for the mrsc readers: marks as SourceLoc, duplicate and unknown
// keys rejected, scalars never auto-converted (`off`, `yes`, `no` stay text). Shared by every reader.
#pragma once

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Probability.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrsc::yaml {

// Parses text as YAML; every yaml-cpp failure (syntax, nesting depth) becomes an InputError.
YAML::Node load(const std::string& text, const std::string& file);

class Context {
public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourceLoc loc(const YAML::Node& n) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  // The entries of a map in file order; rejects a non-map, non-scalar keys, duplicate keys, and
  // (when `allowed` is non-empty) keys outside `allowed`. `what` names the map in messages.
  std::vector<std::pair<YAML::Node, YAML::Node>> entries(const YAML::Node& map, const std::string& what,
                                                         std::initializer_list<std::string_view> allowed = {}) const;
  // The value of a required key (after entries() has checked the map).
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const;

  // A scalar's text; rejects maps, sequences and null (`~` or an empty value).
  std::string scalar(const YAML::Node& n, const std::string& what) const;
  // A sequence's items; rejects anything else.
  std::vector<YAML::Node> items(const YAML::Node& n, const std::string& what) const;
  // A probability in [0, 1], exactly (decimal or fraction), or an expression over the declared
  // parameters (docs/model-format.md, "Parameters") whose value at the current point is in [0, 1].
  Probability probability(const YAML::Node& n, const std::string& what) const;

  // The parameters probabilities may be written over: names in declaration order and their values.
  void set_parameters(std::vector<std::string> names, std::vector<mpq_class> values) {
    parameter_names_ = std::move(names);
    parameter_values_ = std::move(values);
  }
  // A literal or an expression over the parameters, not range-checked; nullopt and *why on failure.
  std::optional<Probability> parse_probability(const std::string& text, std::string* why) const;
  // "1/2" for a literal, "1 - misread = 0.885" for an expression: how messages show a probability.
  static std::string shown(const std::string& text, const Probability& p);
  // A whole number in [lo, hi].
  long long integer(const YAML::Node& n, const std::string& what, long long lo, long long hi) const;

  // True when the scalar was written in quotes (so rule-text offsets shift by one column).
  static bool quoted(const YAML::Node& n) { return n.Tag() == "!"; }

private:
  std::string file_;
  std::vector<std::string> parameter_names_;
  std::vector<mpq_class> parameter_values_;
};

}  // namespace mrsc::yaml
