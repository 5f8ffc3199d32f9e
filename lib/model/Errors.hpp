// The error types every layer throws; the CLI maps each to one exit code (README, "Exit codes").
// InputError = invalid input (exit 2); LimitError, AnalysisError, ResourceError = the job could not
// finish (exit 3); StoppedError = --time-limit (exit 3) or SIGINT/SIGTERM (exit 130).
#pragma once

#include "mrsc/model/SourceLoc.hpp"

#include <stdexcept>
#include <string>

namespace mrsc {

// Invalid input: a model file, a layout file, or a command-line value. The message names the place
// (file:line:column when known), the state/rule/observation by name and what was expected.
class InputError : public std::runtime_error {
public:
  InputError(const SourceLoc& loc, const std::string& message)
      : std::runtime_error(loc.str() + ": error: " + message), loc_(loc), message_(message) {}
  explicit InputError(const std::string& message) : std::runtime_error("error: " + message), message_(message) {}
  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }

private:
  SourceLoc loc_;
  std::string message_;
};

// A guard stopped the job before it exhausted the machine (--max-states, --time-limit ...).
class LimitError : public std::runtime_error {
public:
  explicit LimitError(const std::string& message) : std::runtime_error("error: " + message) {}
};

// A numerical method failed: no convergence, residual too large, singular system. Never silent.
class AnalysisError : public std::runtime_error {
public:
  explicit AnalysisError(const std::string& message) : std::runtime_error("error: " + message) {}
};

// The machine refused what the job needs: a thread, disk space for an output file (exit 3).
class ResourceError : public std::runtime_error {
public:
  explicit ResourceError(const std::string& message) : std::runtime_error("error: " + message) {}
};

// The run was stopped from outside the computation (StopCondition.hpp). Not a LimitError: code that
// turns a guard into a "skipped" note must not swallow a stop the user asked for.
class StoppedError : public std::runtime_error {
public:
  enum class Why { TimeLimit, Signal };
  StoppedError(Why why, const std::string& message) : std::runtime_error("error: " + message), why_(why) {}
  Why why() const { return why_; }

private:
  Why why_;
};

}  // namespace mrsc
