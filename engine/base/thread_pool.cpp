#include "engine/base/thread_pool.h"

#include <algorithm>
#include <utility>

namespace loci {

std::size_t ThreadPool::resolve(std::size_t n) {
  if (n > 0) return n;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(std::size_t threads) {
  const std::size_t n = resolve(threads);
  workers_.reserve(n - 1);
  for (std::size_t w = 1; w < n; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(std::size_t tasks, const std::function<void(std::size_t, std::size_t)>& fn) {
  if (tasks == 0) return;
  {
    std::lock_guard lock(mutex_);
    fn_ = &fn;
    tasks_ = tasks;
    next_ = finished_ = 0;
    failure_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return finished_ == tasks_; });
  fn_ = nullptr;
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

// Takes tasks until none is left; the last to finish wakes the caller.
void ThreadPool::drain(std::size_t worker) {
  std::unique_lock lock(mutex_);
  while (next_ < tasks_) {
    const std::size_t task = next_++;
    const auto* fn = fn_;
    lock.unlock();
    std::exception_ptr failed;
    try {
      (*fn)(task, worker);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    if (failed && (!failure_ || task < failedTask_)) {
      failure_ = failed;
      failedTask_ = task;
    }
    if (++finished_ == tasks_) done_.notify_all();
  }
}

void ThreadPool::work(std::size_t worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(worker);
  }
}

}  // namespace loci
