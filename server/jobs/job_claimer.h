#pragma once
// Ingestion workers of a shared store: threads that claim jobs from the store (any node's uploads)
// under a lease, renew it while they work and give the job up when the lease is lost (another
// worker took it over after this one stalled). A worker killed mid-job simply stops renewing; its
// job is claimed again once the lease runs out. The jobs' own work is run_ingestion_job's.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "services.h"
#include "store/postgres_store.h"

namespace vp::server {

class JobClaimer {
 public:
  /// Claims with `threads` threads; a job whose lease ran out `max_attempts` times fails.
  JobClaimer(Services& services, PostgresStore& store, std::size_t threads,
             std::chrono::seconds lease, int max_attempts = 5);
  ~JobClaimer();
  JobClaimer(const JobClaimer&) = delete;
  JobClaimer& operator=(const JobClaimer&) = delete;

  /// Stops claiming; a running job is abandoned and given back (pending). Idempotent.
  void stop();
  std::size_t active() const { return active_.load(); }

 private:
  void run(std::size_t thread);
  void work(const JobRecord& job, const std::string& worker);

  Services& services_;
  PostgresStore& store_;
  std::chrono::seconds lease_;
  int max_attempts_;
  std::string prefix_;  ///< host:pid, each thread's id appended
  std::atomic<bool> stopping_{false};
  std::atomic<std::size_t> active_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> threads_;
};

}  // namespace vp::server
