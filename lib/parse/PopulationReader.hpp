// Reads a population world (docs/model-format.md, "Population worlds"; dissertation Section 5.2):
// `world.kind: population` and the task's target allocations, into Model::population.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/parse/YamlNodes.hpp"

namespace mrsc {

// Declares the task states (the keys of task.states, terminal ones included, in file order; the
// terminals are those of task.terminal) and reads roles, view, observations, actions, initial
// allocation, targets, tolerance and corridors. task.start and task.edges are the caller's.
// Throws InputError with file:line:column on the first problem.
void read_population_world(const yaml::Context& y, const YAML::Node& world, const YAML::Node& task, Model& model);

// A share as the population format writes it: "30%" or an exact fraction or decimal in [0, 1]
// ("1/3", "0.25"). nullopt when the text is neither; *why says what is wrong.
std::optional<mpq_class> parse_share(std::string_view text, std::string* why = nullptr);

}  // namespace mrsc
