// The cooperative stop (model/StopCondition.hpp): the signal flag is one lock-free counter, so the
// handler only increments it; everything else runs on the threads that poll.
#include "mrsc/model/StopCondition.hpp"

#include "mrsc/model/Errors.hpp"

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <string_view>
#include <cstdio>

namespace mrsc {
namespace {

std::atomic<int> g_signals{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free counter");

// One Ctrl-C can arrive as two signals microseconds apart: GNU timeout sends its signal to the child
// and then to the child's process group, and a shell may do the same. A second signal counts only
// when it comes this long after the first (a person pressing twice takes longer), so that one stop
// request still ends with the partial result instead of the hard stop of "interrupted twice".
constexpr std::int64_t kRepeatWindowNs = 100'000'000;  // 100 ms
std::atomic<std::int64_t> g_first_signal_ns{0};
static_assert(std::atomic<std::int64_t>::is_always_lock_free, "the signal handler needs a lock-free time");

std::int64_t monotonic_ns() {  // clock_gettime is async-signal-safe (POSIX.1-2008)
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

extern "C" void on_stop_signal(int) {
  const std::int64_t now = monotonic_ns();
  if (g_signals.load(std::memory_order_relaxed) == 0) {
    g_first_signal_ns.store(now, std::memory_order_relaxed);
  } else if (now - g_first_signal_ns.load(std::memory_order_relaxed) < kRepeatWindowNs) {
    return;  // the same request delivered twice
  }
  g_signals.fetch_add(1, std::memory_order_relaxed);
}

std::string number(double x, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

}  // namespace

std::string describe(const Progress& p, double seconds) {
  std::string out = p.stage;
  if (*p.unit) {
    out += ": " + std::to_string(p.done);
    if (p.total) out += "/" + std::to_string(p.total);
    out += std::string(" ") + p.unit;
    if (p.waiting) out += ", " + std::to_string(p.waiting) + " waiting";
    if (seconds >= 0.5 && p.done > 0) out += ", " + number(static_cast<double>(p.done) / seconds, "%.3g") + "/s";
  }
  if (p.best) out += ", best " + (p.best_name.empty() ? std::string("score") : p.best_name) + " so far " + number(*p.best, "%.6g");
  return out;
}

StopCondition::StopCondition() : start_(Clock::now()), last_sink_(start_) {}

void StopCondition::set_time_limit(double seconds) {
  limit_ = seconds;
  deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

void StopCondition::set_progress(ProgressSink sink, double interval) {
  sink_ = std::move(sink);
  interval_ = interval;
}

void StopCondition::install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a blocking read goes on; the run stops at its next poll
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int StopCondition::signals_received() { return g_signals.load(std::memory_order_relaxed); }
void StopCondition::request_stop() { g_signals.fetch_add(1, std::memory_order_relaxed); }
void StopCondition::reset_signals() { g_signals.store(0, std::memory_order_relaxed); }

std::string StopCondition::last_progress() const {
  std::lock_guard lock(mutex_);
  std::string out;
  for (const Progress& p : last_) out += (out.empty() ? "" : "; ") + describe(p);
  return out;
}

std::string StopCondition::stop_message(const char* where) const {
  std::string why = interrupted() ? std::string("interrupted")
                                  : "the time limit of " + number(limit_.value_or(0.0), "%g") + " s (--time-limit) was reached";
  std::string stage = where ? where : "running";
  {
    std::lock_guard lock(mutex_);
    if (!where && !last_.empty()) stage = last_.back().stage;
  }
  std::string msg = why + " while " + stage + ", after " + number(elapsed_seconds(), "%.3g") + " s";
  const std::string done = last_progress();
  if (!done.empty()) msg += "; done so far: " + done;
  return msg;
}

void StopCondition::check(const char* where) const {
  if (!stop_requested()) return;
  throw StoppedError(interrupted() ? StoppedError::Why::Signal : StoppedError::Why::TimeLimit, stop_message(where));
}

void StopCondition::report(const Progress& p) const {
  const auto now = Clock::now();
  bool due = false;
  {
    std::lock_guard lock(mutex_);
    auto it = std::find_if(last_.begin(), last_.end(), [&](const Progress& q) { return std::string_view(q.stage) == p.stage; });
    if (it == last_.end()) last_.push_back(p);
    else *it = p;
    if (sink_ && std::chrono::duration<double>(now - last_sink_).count() >= interval_) {
      last_sink_ = now;
      due = true;
    }
  }
  if (due) sink_(p, std::chrono::duration<double>(now - start_).count());
  check(p.stage);
}

}  // namespace mrsc
