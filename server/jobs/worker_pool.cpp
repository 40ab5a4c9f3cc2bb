#include "jobs/worker_pool.h"

#include <tuple>

namespace vp::server {

WorkerPool::WorkerPool(std::size_t workers, std::size_t capacity, Work work)
    : work_(std::move(work)), capacity_(capacity) {
  for (std::size_t i = 0; i < std::max<std::size_t>(1, workers); ++i) {
    threads_.emplace_back([this] { run(); });
  }
}

WorkerPool::~WorkerPool() {
  stop();
}

bool WorkerPool::submit(std::int64_t job_id) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || queue_.size() >= capacity_) return false;
    queue_.emplace_back(job_id, std::chrono::steady_clock::now());
  }
  wake_.notify_one();
  return true;
}

void WorkerPool::submit_unbounded(std::int64_t job_id) {
  {
    std::lock_guard lock(mutex_);
    queue_.emplace_back(job_id, std::chrono::steady_clock::now());
  }
  wake_.notify_one();
}

void WorkerPool::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  threads_.clear();
}

std::size_t WorkerPool::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void WorkerPool::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return (queue_.empty() && active_ == 0) || stopping_; });
}

void WorkerPool::run() {
  for (;;) {
    std::int64_t job_id = 0;
    std::chrono::steady_clock::time_point queued_at;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      std::tie(job_id, queued_at) = queue_.front();
      queue_.pop_front();
      ++active_;
    }
    // The work function reports its own failures (into the job row); nothing may escape a thread.
    try {
      work_(job_id, std::chrono::steady_clock::now() - queued_at);
    } catch (...) {
    }
    {
      std::lock_guard lock(mutex_);
      --active_;
    }
    idle_.notify_all();
  }
}

}  // namespace vp::server
