#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace slung::python {

/// A fixed set of worker threads taking jobs from one queue. The module keeps
/// one pool and reuses it across calls (thread start-up is not paid per
/// rollout); it is resized when a call asks for another thread count.
class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return static_cast<int>(threads_.size()); }
  /// Queues `job`; a job must not throw (catch inside it).
  void Submit(std::function<void()> job);

 private:
  void Work();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

/// Counts finished jobs; Wait() returns when all `total` are done or the
/// timeout passed (so the caller can check for Ctrl-C in between).
class JobLatch {
 public:
  explicit JobLatch(std::size_t total) : remaining_(total) {}
  void Done();
  /// True when every job is done.
  bool WaitFor(int milliseconds);

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  std::size_t remaining_;
};

}  // namespace slung::python
