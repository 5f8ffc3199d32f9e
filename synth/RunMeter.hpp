// What every synthesis method reports about its own run: the evaluator calls and their time since it
// started, the whole wall-clock time; and the one number format of the decision texts.
#pragma once

#include "mrsc/synth/Synthesize.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace mrsc::synth {

class RunMeter {
public:
  explicit RunMeter(const Evaluator& evaluator)
      : t0_(std::chrono::steady_clock::now()), evaluations0_(evaluator.evaluations()), seconds0_(evaluator.seconds()) {}

  // Fills out.evaluations, out.evaluation_seconds and out.seconds for the run so far.
  void stop(SynthesisResult& out, const Evaluator& evaluator) const {
    out.evaluations = evaluator.evaluations() - evaluations0_;
    out.evaluation_seconds = evaluator.seconds() - seconds0_;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

private:
  std::chrono::steady_clock::time_point t0_;
  long evaluations0_;
  double seconds0_;
};

// Numbers in decision texts: six significant digits.
inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace mrsc::synth
