#pragma once
// One ingestion job: read the upload from the job row, run the pipeline, write the model with all
// its rows and mark the job done in one transaction, then add it to the index. Failures are
// recorded in the job row; a job abandoned at shutdown stays running and is resumed at the next
// start.
#include <chrono>
#include <cstdint>
#include <functional>

#include "services.h"

namespace vp::server {

/// `waited`: the job's time in the queue (a stage of /metrics). With a shared store, an
/// unreachable database leaves the job as it is and throws its vp::Error(unavailable).
void run_ingestion_job(std::int64_t job_id, std::chrono::duration<double> waited,
                       Services& services, const std::function<bool()>& stopping);

/// Re-queues the jobs a previous run left pending or running; returns how many.
std::size_t resume_unfinished_jobs(Services& services);

}  // namespace vp::server
