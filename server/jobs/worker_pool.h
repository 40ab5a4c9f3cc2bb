#pragma once
// The ingestion worker pool: a bounded queue of job ids served by its own threads (never the I/O
// threads). Stopping lets each worker finish or abandon its current job (the work function watches
// `stopping()`); queued ids stay pending in the store and run again after a restart.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vp::server {

class WorkerPool {
 public:
  /// `waited`: how long the job sat in the queue.
  using Work = std::function<void(std::int64_t job_id, std::chrono::duration<double> waited)>;

  /// `capacity`: most ids waiting (not counting the ones being worked on).
  WorkerPool(std::size_t workers, std::size_t capacity, Work work);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Queues a job; false when the queue is full or the pool is stopping.
  bool submit(std::int64_t job_id);
  /// Queues a job whatever the capacity (jobs resumed at start-up).
  void submit_unbounded(std::int64_t job_id);
  /// Stops taking work and joins the workers. Idempotent.
  void stop();
  bool stopping() const { return stopping_.load(); }
  std::size_t queued() const;
  std::size_t active() const { return active_.load(); }
  std::size_t capacity() const { return capacity_; }
  /// Blocks until nothing is queued or running (tests).
  void wait_idle();

 private:
  void run();

  Work work_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::deque<std::pair<std::int64_t, std::chrono::steady_clock::time_point>> queue_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::size_t> active_{0};
  std::vector<std::thread> threads_;
};

}  // namespace vp::server
