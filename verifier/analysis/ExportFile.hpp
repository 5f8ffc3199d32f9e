// What the exporters share: model/Files.hpp's OutputFile (whole or not at all), probabilities
// written so that PRISM reads back the very number (doubles to 17 digits, rationals as n/d), DOT text.
#pragma once

#include "mrsc/model/Files.hpp"

#include <gmpxx.h>

#include <cstdio>
#include <string>
#include <string_view>

namespace mrsc {

// %.17g: the shortest decimal form that always reads back as the same double.
inline void write_probability(std::FILE* f, double p) { std::fprintf(f, "%.17g", p); }
// n/d (or n), which PRISM's -exact engine reads as that fraction.
inline void write_probability(std::FILE* f, const mpq_class& p) { std::fputs(p.get_str().c_str(), f); }

// The text of a Graphviz quoted string (without the quotes): '"' and '\\' escaped.
inline std::string dot_escaped(std::string_view s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o.push_back('\\');
    o.push_back(c);
  }
  return o;
}

}  // namespace mrsc
