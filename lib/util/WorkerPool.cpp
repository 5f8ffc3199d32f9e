// The parked worker threads of lib/util/WorkerPool.hpp: one condition variable per thread,
// woken with its job; the thread parks itself again when the job is done.
#include "mrsc/util/WorkerPool.hpp"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace mrsc {

struct WorkerPool::Worker {
  std::thread thread;
  std::shared_ptr<PooledJob> job;  // set (under the pool's mutex) to wake the thread
  std::atomic<bool> has_job{false};  // job != nullptr, set with it: what the thread watches before it sleeps
  std::condition_variable wake;
};

namespace {
WorkerPool* the_pool = nullptr;
std::once_flag the_pool_once;
// After fork() only the forking thread exists: the child must not hand jobs to the parent's threads.
// The old pool is left as it is (its threads are gone; freeing it would end the child).
void new_pool_in_child() { the_pool = new WorkerPool; }
}  // namespace

int hardware_threads() {
  static const int threads = [] {
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(std::min(hw, 1u << 20));
  }();
  return threads;
}

WorkerPool& WorkerPool::shared() {
  std::call_once(the_pool_once, [] {
    the_pool = new WorkerPool;
    pthread_atfork(nullptr, nullptr, new_pool_in_child);
  });
  return *the_pool;
}

namespace {
// How long a thread watches a flag before it sleeps on its condition variable. Measured on the
// development VM (docs/performance.md): a wake-up through the kernel takes 10-50 µs there, and
// BM_Chain/64 on two threads (a 0.17 ms call) lost a sixth of its time to the two of each call. A
// bound, so that a thread without work gives its core back soon, also when the cores are shared.
constexpr auto kSpin = std::chrono::microseconds(50);

// True once ready() is, or false after kSpin.
template <class Ready>
bool watch(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 0;; ++k) {
    if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if ((k & 63) == 63 && std::chrono::steady_clock::now() >= until) return ready();
  }
}
}  // namespace

void PooledJob::wait() {
  // Seen set (acquire): the job's effects are visible here. The worker may still be in its
  // notify_all, but it holds its own reference to the job until after it, so the caller may let go
  // of its reference at once (no need to take mutex_ and wait for the worker to leave it).
  if (watch([&] { return done_.load(std::memory_order_acquire); })) return;
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [&] { return done_.load(std::memory_order_relaxed); });
}

void WorkerPool::serve(Worker* w) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (w->job == nullptr) {
      lock.unlock();
      watch([&] { return w->has_job.load(std::memory_order_acquire); });
      lock.lock();
    }
    w->wake.wait(lock, [&] { return w->job != nullptr; });
    std::shared_ptr<PooledJob> job = std::move(w->job);
    w->job = nullptr;
    w->has_job.store(false, std::memory_order_relaxed);
    lock.unlock();
    job->job_();
    job->job_ = nullptr;  // the captures go before the caller is told
    // Idle again before the caller is told: a caller that launches its next job as soon as this one
    // is done finds this thread, instead of starting another (it did, now and then, when it was
    // told first).
    lock.lock();
    idle_.push_back(w);
    lock.unlock();
    {
      std::lock_guard done(job->mutex_);
      job->done_.store(true, std::memory_order_release);
      job->finished_.notify_all();
    }
    job.reset();
    lock.lock();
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
    w->has_job.store(true, std::memory_order_release);
    w->wake.notify_one();
    return job;
  }
  idle_.reserve(static_cast<std::size_t>(workers_) + 1);  // so that the push_back of serve() cannot fail
  auto w = std::make_unique<Worker>();
  w->job = job;
  w->has_job.store(true, std::memory_order_relaxed);
  Worker* raw = w.get();
  w->thread = std::thread([this, raw] { serve(raw); });  // may throw std::system_error: nothing changed
  w->thread.detach();  // parked between jobs for the life of the process
  w.release();
  ++workers_;
  return job;
}

}  // namespace mrsc
