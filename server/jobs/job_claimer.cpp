#include "jobs/job_claimer.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include "common/error.h"
#include "jobs/ingestion_job.h"
#include "store/postgres_notifications.h"

namespace vp::server {
namespace {

std::string host_and_pid() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return std::string(host) + ":" + std::to_string(getpid());
}

}  // namespace

JobClaimer::JobClaimer(Services& services, PostgresStore& store, std::size_t threads,
                       std::chrono::seconds lease, int max_attempts)
    : services_(services),
      store_(store),
      lease_(lease),
      max_attempts_(max_attempts),
      prefix_(host_and_pid()) {
  for (std::size_t i = 0; i < std::max<std::size_t>(1, threads); ++i) {
    threads_.emplace_back([this, i] { run(i); });
  }
}

JobClaimer::~JobClaimer() {
  stop();
}

void JobClaimer::stop() {
  stopping_ = true;
  wake_.notify_all();
  for (auto& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
}

void JobClaimer::work(const JobRecord& job, const std::string& worker) {
  // The lease is renewed at a third of its length on a thread of its own; a lost lease (or a
  // stop) abandons the job through the pipeline's progress callback.
  std::atomic<bool> lost{false};
  std::atomic<bool> finished{false};
  std::mutex renew_mutex;
  std::condition_variable renew_wake;
  std::thread renewer([&] {
    const auto period =
        std::max(std::chrono::milliseconds(lease_) / 3, std::chrono::milliseconds(200));
    std::unique_lock lock(renew_mutex);
    while (!renew_wake.wait_for(lock, period, [&] { return finished.load(); })) {
      try {
        if (!store_.renew_lease(job.id, worker, lease_)) {
          // Ended meanwhile (its completion lets go of the lease), or taken over.
          if (finished) return;
          spdlog::warn("job {}: lease lost (another worker took it over)", job.id);
          lost = true;
          return;
        }
      } catch (const Error& e) {  // the store is down: keep trying while the lease may last
        spdlog::warn("job {}: cannot renew its lease: {}", job.id, e.what());
      }
    }
  });
  ++active_;
  try {
    run_ingestion_job(job.id, std::chrono::duration<double>(0), services_,
                      [&] { return stopping_.load() || lost.load(); });
  } catch (const std::exception& e) {
    spdlog::warn("job {}: left for another attempt: {}", job.id, e.what());
  }
  --active_;
  {
    std::lock_guard lock(renew_mutex);
    finished = true;
  }
  renew_wake.notify_all();
  renewer.join();
  if (stopping_ && !lost) {
    try {
      store_.release_job(job.id, worker);
    } catch (const Error&) {  // its lease runs out instead
    }
  }
}

void JobClaimer::run(std::size_t thread) {
  const std::string worker = prefix_ + ":" + std::to_string(thread);
  PostgresNotifications notifications(store_.url(), "jobs");
  bool reported = false;
  while (!stopping_) {
    std::optional<JobRecord> job;
    try {
      job = store_.claim_job(worker, lease_, max_attempts_);
      if (reported) spdlog::info("worker {}: the store answers again", worker);
      reported = false;
    } catch (const Error& e) {
      if (!reported) spdlog::warn("worker {}: cannot claim jobs: {}", worker, e.what());
      reported = true;
    }
    if (job) {
      spdlog::info("worker {} claimed job {} ({})", worker, job->id, to_string(job->kind));
      work(*job, worker);
      continue;
    }
    // Nothing to do: woken by a new job's NOTIFY, or after a second (a lease that ran out).
    try {
      if (!reported) {
        notifications.wait(std::chrono::milliseconds(1000));
        continue;
      }
    } catch (const Error&) {
    }
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::milliseconds(500), [&] { return stopping_.load(); });
  }
}

}  // namespace vp::server
