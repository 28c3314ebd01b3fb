// A small pool of worker threads for data-parallel loops (parallel BP passes,
// junction-tree subtrees, Gibbs chains), on std::thread alone.
//
// run(tasks, fn) calls fn(task, worker) once for every task in [0, tasks), on the
// workers and the calling thread, and returns when all have finished; `worker` in
// [0, threads()) names the thread (for per-thread scratch memory). Which thread runs
// which task is not fixed, so callers that want the same result at any thread count
// give each task its own output and combine the outputs in task order. When tasks
// throw, the exception of the lowest-numbered one is rethrown in the caller, after
// every task has finished or thrown. One run at a time: run() is not re-entrant and
// not for concurrent callers.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace loci {

class ThreadPool {
 public:
  // `threads` counts the caller: 1 starts no worker and runs every task inline.
  explicit ThreadPool(std::size_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t threads() const { return workers_.size() + 1; }
  void run(std::size_t tasks, const std::function<void(std::size_t task, std::size_t worker)>& fn);

  // The threads to use for a request of n (0: the machine's hardware threads).
  static std::size_t resolve(std::size_t n);

 private:
  void work(std::size_t worker);
  void drain(std::size_t worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t, std::size_t)>* fn_ = nullptr;
  std::size_t tasks_ = 0, next_ = 0, finished_ = 0, generation_ = 0;
  std::size_t failedTask_ = 0;
  std::exception_ptr failure_;
  bool stop_ = false;
};

}  // namespace loci
