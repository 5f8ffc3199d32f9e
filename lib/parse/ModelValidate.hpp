// Whole-model checks after reading: the task is a DAG with paths to terminals, distributions sum
// correctly, triggers are respected. Errors throw InputError; warnings are appended.
#pragma once

#include "mrsc/model/Model.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <vector>

namespace mrsc {

// Throws InputError on the first error (docs/model-format.md, "Validation"); appends warnings.
void validate_model(const Model& model, std::vector<Diagnostic>& warnings);

}  // namespace mrsc
