// What every long command shares about its run: --time-limit, --max-input-bytes, --progress and
// --quiet, the StopCondition the engines poll, the progress line on stderr and the hard stop behind it.
#pragma once

#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/model/StopCondition.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace mrsc::cli {

struct RunArgs {
  std::optional<std::string> time_limit, max_input_bytes;  // text, checked when the run starts
  bool progress = false;
  bool quiet = false;
  std::vector<std::string> params;  // --param NAME=VALUE, in order (add_param_option)
};

// Adds --max-input-bytes to any command that reads a file; with `long_running`, also --time-limit,
// --progress and (when `quiet` is true) --quiet.
void add_run_options(CLI::App* cmd, const std::shared_ptr<RunArgs>& args, bool long_running, bool quiet = true);

// Adds --param NAME=VALUE (repeatable) to a command that reads a model: the value of a parameter the
// model declares (docs/model-format.md, "Parameters"). The one place that defines the option.
void add_param_option(CLI::App* cmd, const std::shared_ptr<RunArgs>& args);
// The --param settings, parsed exactly (InputError when malformed).
std::vector<ParameterSetting> parameter_settings(const RunArgs& args);

// --max-input-bytes, checked (the default when not given).
std::uint64_t max_input_bytes(const RunArgs& args);

// One line on stderr, rewritten in place while a run lasts and cleared before the results.
class ProgressLine {
public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ~ProgressLine() { clear(); }
  bool enabled() const { return enabled_; }
  void show(const std::string& text);
  void clear();

private:
  bool enabled_;
  bool shown_ = false;
};

// The run of one command: builds the StopCondition from the arguments, installs the SIGINT/SIGTERM
// handlers, shows progress (stderr a terminal or --progress, never with --quiet) and starts the
// supervisor thread, which ends the process when the cooperative stop does not come: at a second
// signal (exit 130) or one second after the time limit (exit 3), removing unfinished output files.
class RunContext {
public:
  RunContext(const RunArgs& args, const char* command, bool json);
  ~RunContext();
  RunContext(const RunContext&) = delete;
  RunContext& operator=(const RunContext&) = delete;

  const StopCondition* stop() const { return &stop_; }
  // The computation is over (results in hand, partial or not): clears the progress line and ends the
  // supervisor, so that printing the results cannot be cut short by it.
  void computed();
  ProgressLine& progress() { return line_; }
  bool quiet() const { return quiet_; }
  std::uint64_t max_input_bytes() const { return max_input_; }
  const std::vector<ParameterSetting>& parameters() const { return parameters_; }

private:
  void supervise();

  StopCondition stop_;
  ProgressLine line_;
  std::string command_;
  bool json_ = false;
  bool quiet_ = false;
  std::uint64_t max_input_ = 0;
  std::vector<ParameterSetting> parameters_;
  std::atomic<bool> done_{false};
  std::thread supervisor_;
};

// How long after the time limit the supervisor waits for the cooperative stop before it ends the run.
inline constexpr double kHardStopGrace = 1.0;

}  // namespace mrsc::cli
