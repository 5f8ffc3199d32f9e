// The cooperative stop of issue 12 (defect 8, "Long runs"): a deadline and a signal flag that the
// engines poll, and the message saying what was done when it stops a run.
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/StopCondition.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <thread>

using namespace mrsc;

TEST_CASE("a stop condition without a time limit or a signal never stops", "[stop]") {
  StopCondition::reset_signals();
  StopCondition s;
  CHECK_FALSE(s.stop_requested());
  CHECK_NOTHROW(s.check("testing"));
}

TEST_CASE("past its time limit a stop condition throws a time-limit StoppedError saying what was done", "[stop]") {
  StopCondition::reset_signals();
  StopCondition s;
  s.set_time_limit(0.01);
  s.report(Progress{"building the chain", "states", 12, 0, 7});
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  CHECK(s.timed_out());
  try {
    s.check("building the chain");
    FAIL("no stop");
  } catch (const StoppedError& e) {
    CHECK(e.why() == StoppedError::Why::TimeLimit);
    CHECK_THAT(e.what(), Catch::Contains("time limit of 0.01 s (--time-limit) was reached while building the chain"));
    CHECK_THAT(e.what(), Catch::Contains("done so far: building the chain: 12 states, 7 waiting"));
  }
}

TEST_CASE("SIGINT and SIGTERM, once the handlers are installed, stop every poll as an interruption", "[stop]") {
  StopCondition::reset_signals();
  StopCondition::install_signal_handlers();
  StopCondition s;
  std::raise(SIGINT);
  CHECK(s.interrupted());
  CHECK_THROWS_AS(s.check("simulating"), StoppedError);
  try {
    s.check("simulating");
  } catch (const StoppedError& e) {
    CHECK(e.why() == StoppedError::Why::Signal);
  }
  // A second signal within 100 ms of the first is the same request delivered twice (GNU timeout
  // signals the child, then its group); one later counts as a second request.
  std::raise(SIGTERM);
  CHECK(StopCondition::signals_received() == 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  std::raise(SIGTERM);
  CHECK(StopCondition::signals_received() == 2);
  StopCondition::reset_signals();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

TEST_CASE("progress goes to the sink at most once per interval, described with its rate", "[stop]") {
  StopCondition::reset_signals();
  StopCondition s;
  int calls = 0;
  std::string last;
  s.set_progress([&](const Progress& p, double seconds) {
    ++calls;
    last = describe(p, seconds);
  }, 0.0);
  s.report(Progress{"synthesis", "evaluations", 3, 10, 0, 0.25, "P(success)"});
  CHECK(calls == 1);
  CHECK_THAT(last, Catch::StartsWith("synthesis: 3/10 evaluations"));
  CHECK_THAT(last, Catch::Contains("best P(success) so far 0.25"));
  s.set_progress([&](const Progress&, double) { ++calls; }, 3600.0);
  s.report(Progress{"synthesis", "evaluations", 4});
  CHECK(calls == 1);
  CHECK(s.last_progress() == "synthesis: 4 evaluations");
}
