// Worker threads kept between calls (simulate(), the chain builder's batches): starting and joining a
// thread costs 30-130 µs here, as much as all the trials of a short run, and twice that on two threads.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace mrsc {

// A job handed to a pooled thread; wait() returns once it has run and its captures are released.
class PooledJob {
public:
  void wait();

private:
  friend class WorkerPool;
  std::function<void()> job_;
  std::mutex mutex_;
  std::condition_variable finished_;
  bool done_ = false;
};

// The process's parked threads. launch() gives a job to an idle one, or starts one (throwing
// std::system_error when the system refuses). Jobs must not throw. Never destroyed: the parked
// threads end with the process, and a process that forks starts a new pool in the child.
class WorkerPool {
public:
  static WorkerPool& shared();
  std::shared_ptr<PooledJob> launch(std::function<void()> job);

private:
  struct Worker;
  void serve(Worker* w);
  std::mutex mutex_;
  std::vector<Worker*> idle_;
  int workers_ = 0;  // started
};

}  // namespace mrsc
