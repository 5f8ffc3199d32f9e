// Models for the synthesis tests: the aliasing example of docs/semantics.md with action triggers (so
// that Fig. 4.4 pairs <a> with <y> and <b> with <x> only), and the example files of the repository.
#pragma once

#include "mrsc/model/Model.hpp"

#include <string>

namespace mrsc::test {

// examples/aliasing/*.yaml's world and task, with `world.actions: {<a>: {trigger: <y>}, <b>: {trigger: <x>}}`
// and no controller.
Model aliasing_world(int robots);

// A repository file, relative to the source tree.
Model example(const std::string& relative_path);
std::string example_path(const std::string& relative_path);

}  // namespace mrsc::test
