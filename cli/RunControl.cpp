// The shared run options and the run's stop, progress line and supervisor (cli/RunControl.hpp).
// The supervisor is the backstop of the cooperative stop: it never touches the engines' data.
#include "RunControl.hpp"

#include "Distributed.hpp"
#include "Mpi.hpp"
#include "Output.hpp"

#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace mrsc::cli {
namespace {

void write_all(int fd, const std::string& text) {
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) return;
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace

void add_param_option(CLI::App* cmd, const std::shared_ptr<RunArgs>& args, bool intervals) {
  std::string help =
      "Set a parameter the model declares (parameters:) to an exact value, e.g. --param misread_flush=0.2, or else a "
      "probability by name: O(S, x), a rule's text without \" = p\", act[K], istate[K], comm[K] (1-based), as sweep --param; "
      "repeatable, each name once; every probability written over a parameter is re-evaluated and the model validated again";
  if (intervals)
    help += ". NAME=LOW:HIGH instead: also bound P(success), P(failure) and E[rounds] (infinite where P(stuck) may be > 0) at "
            "every point of that interval (a box with several), with the points where P(success) and E[rounds] are lowest and "
            "highest (docs/exact-analysis.md, bounds; --bound-gap)";
  cmd->add_option("--param", args->params, help)
      ->type_name(intervals ? "NAME=VALUE|NAME=LOW:HIGH" : "NAME=VALUE")
      ->allow_extra_args(false);  // one value per --param, so a model path after it stays positional
}

std::vector<ParameterSetting> parameter_settings(const RunArgs& args) {
  std::vector<ParameterSetting> out;
  for (const auto& text : args.params) out.push_back(parse_parameter_setting(text));
  return out;
}

void add_run_options(CLI::App* cmd, const std::shared_ptr<RunArgs>& args, bool long_running, bool quiet) {
  cmd->add_option_function<std::string>(
         "--max-input-bytes", [args](const std::string& v) { args->max_input_bytes = v; },
         "Refuse input files larger than this (default " + std::to_string(kDefaultMaxInputBytes) +
             " = 64 MiB); devices and pipes are read up to it")
      ->type_name("BYTES");
  if (!long_running) return;
  cmd->add_option_function<std::string>(
         "--time-limit", [args](const std::string& v) { args->time_limit = v; },
         "Stop after this many seconds with exit 3, saying what was done; simulate and crosscheck print the "
         "estimate so far, synth writes the best controller so far (-o)")
      ->type_name("SECONDS");
  cmd->add_flag("--progress", args->progress, "Show progress on stderr even when it is not a terminal");
  if (quiet) cmd->add_flag("--quiet", args->quiet, "No progress and no model warnings on stderr");
}

std::uint64_t max_input_bytes(const RunArgs& args) {
  if (!args.max_input_bytes) return kDefaultMaxInputBytes;
  return parse_integer("--max-input-bytes", *args.max_input_bytes, 1, 1ull << 40, "an integer between 1 and 2^40");
}

void ProgressLine::show(const std::string& text) {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K%s", text.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::clear() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

// Of the ranks of an MPI job, rank 0 alone shows progress and warnings (cli/Distributed.hpp).
RunContext::RunContext(const RunArgs& args, const char* command, bool json)
    : line_(dist::root() && !args.quiet && (args.progress || ::isatty(::fileno(stderr)))),
      command_(command),
      json_(json),
      quiet_(args.quiet || !dist::root()) {
  max_input_ = cli::max_input_bytes(args);
  parameters_ = parameter_settings(args);
  if (args.time_limit) {
    const double t = parse_real("--time-limit", *args.time_limit, "a positive number of seconds");
    if (!(t > 0) || t > 1e9) throw InputError("--time-limit must be a positive number of seconds, got '" + *args.time_limit + "'");
    stop_.set_time_limit(t);
  }
  if (line_.enabled())
    stop_.set_progress([this](const Progress& p, double seconds) { line_.show("mrsc " + command_ + ": " + describe(p, seconds)); });
  StopCondition::install_signal_handlers();
  supervisor_ = std::thread([this] { supervise(); });
}

RunContext::~RunContext() { computed(); }

void RunContext::computed() {
  done_ = true;
  if (supervisor_.joinable()) supervisor_.join();
  line_.clear();
}

void RunContext::supervise() {
  // Polls rather than waits on the signal: 50 ms is far below what a person notices.
  while (!done_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (done_) return;
    int code = 0;
    std::string message;
    if (StopCondition::signals_received() >= 2) {
      code = 130;
      message = "interrupted twice: stopped at once, without results";
    } else if (stop_.time_limit() && stop_.elapsed_seconds() > *stop_.time_limit() + kHardStopGrace && !mpi::waiting()) {
      // A rank waiting for the others has reached its stop; a rank that cannot stop ends the job
      // through its own supervisor.
      code = 3;
      message = stop_.stop_message() +
                "; the computation reached no point where it could stop with a partial result, so it was ended without one";
    } else {
      continue;
    }
    // The process ends here without unwinding: the other threads may be anywhere.
    remove_pending_outputs();
    std::string text = line_.enabled() ? "\r\033[K" : "";
    text += "error: " + message + "\n";
    write_all(2, text);
    if (json_) write_all(1, error_json(code, nullptr, message) + "\n");
    ::_exit(code);
  }
}

}  // namespace mrsc::cli
