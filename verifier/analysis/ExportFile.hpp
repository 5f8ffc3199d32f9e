// What the exporters share: a file that reports a failed write as an InputError, and probabilities
// written so that PRISM reads back the very number (doubles to 17 digits, rationals as n/d).
#pragma once

#include "model/Errors.hpp"

#include <gmpxx.h>

#include <cstdio>
#include <string>

namespace mrsc {

class ExportFile {
public:
  explicit ExportFile(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw InputError(SourceLoc{path, 0, 0}, "cannot write this file");
  }
  ~ExportFile() {
    if (f_) std::fclose(f_);
  }
  ExportFile(const ExportFile&) = delete;
  ExportFile& operator=(const ExportFile&) = delete;

  std::FILE* get() const { return f_; }
  // Closes the file; a write that failed on the way (a full disk) is an InputError here.
  void close() {
    bool bad = std::ferror(f_) != 0;
    bad = std::fclose(f_) != 0 || bad;
    f_ = nullptr;
    if (bad) throw InputError(SourceLoc{path_, 0, 0}, "error while writing this file");
  }

private:
  std::string path_;
  std::FILE* f_;
};

// %.17g: the shortest decimal form that always reads back as the same double.
inline void write_probability(std::FILE* f, double p) { std::fprintf(f, "%.17g", p); }
// n/d (or n), which PRISM's -exact engine reads as that fraction.
inline void write_probability(std::FILE* f, const mpq_class& p) { std::fputs(p.get_str().c_str(), f); }

}  // namespace mrsc
