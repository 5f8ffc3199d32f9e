// Graphviz's `dot` program for `analyze --svg`: found on PATH and run on DOT text, its SVG captured
// in memory so that the output file is still written whole or not at all (OutputFile).
#pragma once

#include <optional>
#include <string>

namespace mrsc::cli {

// The Debian package that provides `dot`, named in the message when it is missing.
inline constexpr const char* kGraphvizPackage = "graphviz";

// The path of an executable `dot` on PATH, or nothing.
std::optional<std::string> find_graphviz_dot();

// Throws InputError (exit 2) naming the package when `dot` is not on PATH; else its path.
std::string require_graphviz_dot(const std::string& option);

// `dot -Tsvg` run on dot_text: the SVG text. Throws ResourceError when the program cannot be started
// or does not succeed (with what it wrote on stderr).
std::string render_svg(const std::string& dot_program, const std::string& dot_text);

}  // namespace mrsc::cli
