// The cooperative stop of a long run: a deadline (--time-limit) and a flag set by SIGINT/SIGTERM,
// polled by the engines' long loops, which also report their progress through it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace mrsc {

// What a long loop has done so far: shown on the progress line and in the message when it is stopped.
struct Progress {
  const char* stage = "";     // "building the chain", "simulating", "synthesis"
  const char* unit = "";      // what `done` counts: "states", "trials", "evaluations"
  std::uint64_t done = 0;
  std::uint64_t total = 0;    // 0 when not known in advance
  std::uint64_t waiting = 0;  // chain builds: states found but not explored yet
  std::optional<double> best{};  // synthesis: the best score so far
  std::string best_name{};       // what `best` is: "P(success)"
};

// "building the chain: 1200 states, 800 waiting, 950 states/s" (rate over `seconds`, when given).
std::string describe(const Progress& p, double seconds = 0.0);

class StopCondition {
public:
  using Clock = std::chrono::steady_clock;
  using ProgressSink = std::function<void(const Progress&, double seconds)>;

  StopCondition();  // no deadline: only a signal (or request_stop) stops the run

  // --time-limit: the run stops once `seconds` have passed since this call.
  void set_time_limit(double seconds);
  std::optional<double> time_limit() const { return limit_; }
  // Called with the latest progress at most every `interval` seconds, from the reporting thread.
  void set_progress(ProgressSink sink, double interval = 0.5);

  // SIGINT and SIGTERM set the process-wide flag every StopCondition reads. A second signal is left to
  // the caller (signals_received() counts them; cli/RunControl.cpp stops at once on it); one that comes
  // within 100 ms of the first is taken as the same request delivered twice and not counted.
  static void install_signal_handlers();
  static int signals_received();
  // As if a signal had arrived (tests; the supervisor's own stop).
  static void request_stop();
  // Back to no signal received (tests run several stops in one process).
  static void reset_signals();

  bool interrupted() const { return signals_received() > 0; }
  bool timed_out() const { return deadline_ && Clock::now() >= *deadline_; }
  bool stop_requested() const { return interrupted() || timed_out(); }

  // Throws StoppedError when a stop was requested; `where` says what was running ("building the chain").
  void check(const char* where) const;
  // Records the progress (and passes it to the sink when due), then check(p.stage). Call it from one
  // thread at a time.
  void report(const Progress& p) const;

  // The last progress reported by each stage, described ("building the chain: ...; synthesis: 12
  // evaluations"; "" before the first), in the order the stages first reported; safe from any thread.
  std::string last_progress() const;
  double elapsed_seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // The message of the StoppedError check() throws: "the time limit of 5 s ... was reached while
  // building the chain, after 5 s; done so far: ...". Without `where`, the stage last reported.
  std::string stop_message(const char* where = nullptr) const;

private:
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  std::optional<double> limit_;
  ProgressSink sink_;
  double interval_ = 0.5;
  mutable std::mutex mutex_;  // guards last_ and last_sink_
  mutable std::vector<Progress> last_;  // the latest of each stage, in the order the stages first reported
  mutable Clock::time_point last_sink_;
};

// Polls `stop` when there is one: the engines take a nullable pointer in their options.
inline void poll(const StopCondition* stop, const char* where) {
  if (stop) stop->check(where);
}

}  // namespace mrsc
