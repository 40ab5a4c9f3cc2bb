#include "jobs/ingestion_job.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "common/error.h"
#include "pipeline/ingest.h"

namespace vp::server {
namespace {

/// Thrown through the pipeline's progress callback to abandon a job at shutdown.
struct Abandoned {};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void run_ingestion_job(std::int64_t job_id, std::chrono::duration<double> waited,
                       Services& services, const std::function<bool()>& stopping) {
  const auto job = services.store.find_job(job_id);
  if (!job || job->state == JobState::done || job->state == JobState::failed) return;
  services.metrics.observe_ingestion_stage("queue", waited.count());
  const auto started = std::chrono::steady_clock::now();
  const auto upload = services.store.job_upload(job_id);
  if (!upload) {
    services.store.fail_job(job_id, "upload missing");
    return;
  }
  services.store.mark_job_running(job_id);
  try {
    // The same content may have been stored meanwhile (a deleted-and-reuploaded race): nothing to
    // do.
    if (services.store.find_model(job->model_id)) {
      services.store.mark_job_done(job_id);
      return;
    }
    const auto analysing = std::chrono::steady_clock::now();
    const ModelAnalysis analysis =
        ingest_mesh(*upload, job->format_hint, services.settings.ingest, [&](double fraction) {
          if (stopping()) throw Abandoned{};
          services.store.set_job_progress(job_id, 0.95 * fraction);
        });
    if (stopping()) throw Abandoned{};
    services.metrics.observe_ingestion_stage("analysis", seconds_since(analysing));
    // Jobs created by an older server carry no geometry: the model gets it on its first request.
    const auto geometry = services.store.job_geometry(job_id);
    const ModelRecord record = model_record(job->model_id, job->name, job->content_hash,
                                            static_cast<std::int64_t>(upload->size()), analysis);
    // Indexed before the commit that shows the job done, so a client that sees "done" finds the
    // model in queries; until the commit lands, queries skip the id (it has no stored descriptor).
    services.index.insert(record.id, analysis.features);
    const auto storing = std::chrono::steady_clock::now();
    try {
      services.store.complete_job(
          job_id, record, *upload, analysis,
          geometry ? std::span<const std::byte>(*geometry) : std::span<const std::byte>());
    } catch (...) {
      services.index.remove(record.id);
      throw;
    }
    services.metrics.observe_ingestion_stage("store", seconds_since(storing));
    const double seconds = seconds_since(started);
    services.metrics.count_ingestion(true, seconds);
    spdlog::info("job {} done: model {} '{}' ({} triangles) in {:.2f} s", job_id, record.id,
                 record.name, record.triangles, seconds);
  } catch (const Abandoned&) {
    spdlog::info("job {} abandoned at shutdown; it resumes at the next start", job_id);
  } catch (const Error& e) {
    services.store.fail_job(job_id, e.what());
    services.metrics.count_ingestion(false, 0);
    if (e.code() == ErrorCode::internal) {
      spdlog::error("job {} failed: {}", job_id, e.what());
    } else {
      spdlog::info("job {} rejected: {}", job_id, e.what());
    }
  } catch (const std::exception& e) {
    services.store.fail_job(job_id, std::string("internal error: ") + e.what());
    services.metrics.count_ingestion(false, 0);
    spdlog::error("job {} failed: {}", job_id, e.what());
  }
}

std::size_t resume_unfinished_jobs(Services& services) {
  const auto ids = services.store.requeue_unfinished_jobs();
  for (const auto id : ids) services.workers->submit_unbounded(id);
  return ids.size();
}

}  // namespace vp::server
