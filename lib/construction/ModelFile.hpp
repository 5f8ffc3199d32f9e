// The `mrsc/1` file of a construction layout: the generated world and task, and optionally a controller
// section written by hand (the transcribed tables of Section 5.1.3), checked by reading the result back.
#pragma once

#include "mrsc/construction/Layout.hpp"
#include "mrsc/construction/ModelBuilder.hpp"
#include "mrsc/parse/ModelReader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mrsc::construction {

// A YAML file holding only a `controller:` section in the mrsc/1 syntax (docs/model-format.md),
// with any comments, to be attached to a generated world.
struct ControllerText {
  std::string file;
  std::string text;
};

// Reads it and checks it is a mapping with the single key `controller`. Throws InputError.
ControllerText read_controller_file(const std::string& path, std::uint64_t max_bytes = kDefaultMaxInputBytes);
ControllerText controller_from_string(const std::string& text, const std::string& file = "<string>");

struct ModelFile {
  std::string text;                  // the whole mrsc/1 file
  std::vector<Diagnostic> warnings;  // the reader's, located in the controller file where they point there
};

// A comment header (how the file was made and the noise used), write_model_yaml of build_model, then
// the controller section. The result is read back with read_model_string: an error in the
// controller (unknown observation, wrong trigger ...) is an InputError at the controller file's line.
// `layout_name` is how the header names the layout file (e.g. its base name).
ModelFile model_file(const Layout& layout, const BuildOptions& options, const std::string& layout_name,
                     const std::optional<ControllerText>& controller = std::nullopt);

}  // namespace mrsc::construction
