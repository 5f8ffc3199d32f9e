// The pooled threads (lib/util/WorkerPool.hpp): a JobGroup's jobs have all run when it says so, when
// it goes, and when an error unwinds the frame that launched them.
#include "mrsc/util/WorkerPool.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

using namespace mrsc;

namespace {

// A job that takes a while, so that a group that did not wait would be seen leaving early.
void slow_increment(std::atomic<int>& count) {
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  count.fetch_add(1);
}

}  // namespace

TEST_CASE("a JobGroup's jobs have all run once wait() returns, and the group can be used again", "[util]") {
  std::atomic<int> count{0};
  JobGroup group;
  for (int j = 0; j < 4; ++j) group.launch([&] { slow_increment(count); });
  group.wait();
  CHECK(count.load() == 4);
  group.launch([&] { slow_increment(count); });
  group.wait();
  CHECK(count.load() == 5);
}

TEST_CASE("a JobGroup that goes out of scope waits for its jobs, also while an exception unwinds", "[util]") {
  std::atomic<int> count{0};
  {
    JobGroup group;
    for (int j = 0; j < 3; ++j) group.launch([&] { slow_increment(count); });
  }
  CHECK(count.load() == 3);
  try {
    JobGroup group;
    for (int j = 0; j < 3; ++j) group.launch([&] { slow_increment(count); });
    throw std::runtime_error("the launching frame fails");
  } catch (const std::runtime_error&) {
    CHECK(count.load() == 6);  // every job ran before the handler: none outlived the frame's locals
  }
}

TEST_CASE("pooled threads are reused: many small groups one after the other all complete", "[util]") {
  std::atomic<int> count{0};
  for (int round = 0; round < 200; ++round) {
    JobGroup group;
    group.launch([&] { count.fetch_add(1); });
    group.launch([&] { count.fetch_add(1); });
  }
  CHECK(count.load() == 400);
}

TEST_CASE("a job launched as soon as the one before is done runs on the same parked thread, not a new one", "[util]") {
  // A worker is idle again before its caller is told that the job is done (WorkerPool.cpp), so one
  // job at a time never needs a second thread, however fast the caller launches the next.
  std::set<std::thread::id> ran_on;
  std::mutex m;
  for (int round = 0; round < 500; ++round) {
    JobGroup group;
    group.launch([&] {
      std::lock_guard lock(m);
      ran_on.insert(std::this_thread::get_id());
    });
  }
  CHECK(ran_on.size() == 1);
}
