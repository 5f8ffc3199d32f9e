// The cooperative stop (model/StopCondition.hpp): the signal flag is one lock-free counter, so the
// handler only increments it; everything else runs on the threads that poll.
#include "mrsc/model/StopCondition.hpp"

#include "mrsc/model/Errors.hpp"

#include <algorithm>
#include <csignal>
#include <string_view>
#include <cstdio>

namespace mrsc {
namespace {

std::atomic<int> g_signals{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free counter");

extern "C" void on_stop_signal(int) { g_signals.fetch_add(1, std::memory_order_relaxed); }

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
