// The parked worker threads of lib/util/WorkerPool.hpp: one condition variable per thread,
// woken with its job; the thread parks itself again when the job is done.
#include "mrsc/util/WorkerPool.hpp"

#include <pthread.h>

#include <thread>
#include <vector>

namespace mrsc {

struct WorkerPool::Worker {
  std::thread thread;
  std::shared_ptr<PooledJob> job;  // set (under the pool's mutex) to wake the thread
  std::condition_variable wake;
};

namespace {
WorkerPool* the_pool = nullptr;
std::once_flag the_pool_once;
// After fork() only the forking thread exists: the child must not hand jobs to the parent's threads.
// The old pool is left as it is (its threads are gone; freeing it would end the child).
void new_pool_in_child() { the_pool = new WorkerPool; }
}  // namespace

WorkerPool& WorkerPool::shared() {
  std::call_once(the_pool_once, [] {
    the_pool = new WorkerPool;
    pthread_atfork(nullptr, nullptr, new_pool_in_child);
  });
  return *the_pool;
}

void PooledJob::wait() {
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [&] { return done_; });
}

void WorkerPool::serve(Worker* w) {
  std::unique_lock lock(mutex_);
  for (;;) {
    w->wake.wait(lock, [&] { return w->job != nullptr; });
    std::shared_ptr<PooledJob> job = std::move(w->job);
    w->job = nullptr;
    lock.unlock();
    job->job_();
    job->job_ = nullptr;  // the captures go before the caller is told
    {
      std::lock_guard done(job->mutex_);
      job->done_ = true;
      job->finished_.notify_all();
    }
    job.reset();
    lock.lock();
    idle_.push_back(w);
  }
}

std::shared_ptr<PooledJob> WorkerPool::launch(std::function<void()> fn) {
  auto job = std::make_shared<PooledJob>();
  job->job_ = std::move(fn);
  std::lock_guard lock(mutex_);
  if (!idle_.empty()) {
    Worker* w = idle_.back();
    idle_.pop_back();
    w->job = job;
    w->wake.notify_one();
    return job;
  }
  idle_.reserve(static_cast<std::size_t>(workers_) + 1);  // so that the push_back of serve() cannot fail
  auto w = std::make_unique<Worker>();
  w->job = job;
  Worker* raw = w.get();
  w->thread = std::thread([this, raw] { serve(raw); });  // may throw std::system_error: nothing changed
  w->thread.detach();  // parked between jobs for the life of the process
  w.release();
  ++workers_;
  return job;
}

}  // namespace mrsc
