// Worker threads kept between calls (simulate(), the chain builder's batches): starting and joining a
// thread costs 30-130 µs here, as much as all the trials of a short run, and twice that on two threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace mrsc {

// The machine's hardware threads (std::thread::hardware_concurrency, at least 1), asked once per
// process: glibc reads /sys for it on every call, 6 µs here, which is what a short simulate() call
// on two threads spent on asking it twice.
int hardware_threads();

// A job handed to a pooled thread; wait() returns once it has run and its captures are released.
class PooledJob {
public:
  void wait();

private:
  friend class WorkerPool;
  std::function<void()> job_;
  std::mutex mutex_;
  std::condition_variable finished_;
  std::atomic<bool> done_{false};  // set under mutex_; read without it while wait() spins
};

// The process's parked threads. launch() gives a job to an idle one, or starts one (throwing
// std::system_error when the system refuses). Jobs must not throw. Never destroyed: the parked
// threads end with the process, and a process that forks starts a new pool in the child.
// A thread that has just finished a job, and a caller waiting for one, first watch for a few tens
// of microseconds before they sleep (kSpin, WorkerPool.cpp): waking a sleeping thread costs about as
// much here, twice per call, which is what a short simulate() call takes on two threads.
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

// The jobs one frame launched, every one waited for when the group goes, also while an error unwinds
// the frame: jobs that use the frame's locals never outlive them (the chain builder's batches and
// simulate()'s workers).
class JobGroup {
public:
  JobGroup() = default;
  JobGroup(const JobGroup&) = delete;
  JobGroup& operator=(const JobGroup&) = delete;
  ~JobGroup() { wait(); }
  void reserve(std::size_t jobs) { jobs_.reserve(jobs); }
  // WorkerPool::launch; std::system_error when the system refuses a thread (nothing is launched then).
  void launch(std::function<void()> job) {
    jobs_.reserve(jobs_.size() + 1);  // nothing can throw between the launch and its record
    jobs_.push_back(WorkerPool::shared().launch(std::move(job)));
  }
  // Returns once every job launched so far has run.
  void wait() {
    for (auto& job : jobs_) job->wait();
    jobs_.clear();
  }

private:
  std::vector<std::shared_ptr<PooledJob>> jobs_;
};

}  // namespace mrsc
