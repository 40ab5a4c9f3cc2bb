#include "jobs/ingestion_job.h"

#include <spdlog/spdlog.h>

#include <chrono>

#include "common/error.h"
#include "jobs/thumbnail_job.h"
#include "pipeline/ingest.h"

namespace vp::server {
namespace {

/// Thrown through the pipeline's progress callback to abandon a job at shutdown.
struct Abandoned {};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

namespace {

// Recomputes a stored model's descriptor from its stored file (a model stored before the
// descriptor record); the model stays listed meanwhile and joins the index when done.
void reanalyze(const JobRecord& job, Services& services, const std::function<bool()>& stopping) {
  const auto file = services.store.original_file(job.model_id);
  if (!file) {  // deleted meanwhile
    services.store.mark_job_done(job.id);
    return;
  }
  IngestSettings settings = services.settings.ingest;
  settings.descriptors_only = true;
  const ModelAnalysis analysis = ingest_mesh(
      *file, job.format_hint, settings, services.search.comparer(), [&](double fraction) {
        if (stopping()) throw Abandoned{};
        services.store.set_job_progress(job.id, 0.95 * fraction);
      });
  if (stopping()) throw Abandoned{};
  services.store.complete_reanalysis(job.id, job.model_id, analysis,
                                     services.search.comparer().signature_key());
  // A shared store's models reach every node's index through its change log.
  if (!services.store.shared()) services.index.insert({job.model_id, job.name, analysis.signature});
  spdlog::info("job {} done: model {} reanalysed", job.id, job.model_id);
}

void ingest(const JobRecord& job, Services& services, const std::function<bool()>& stopping,
            std::chrono::steady_clock::time_point started) {
  // The mesh the upload route parsed, when this process holds it (taken whatever happens next).
  const std::shared_ptr<const LoadedMesh> parsed =
      services.parsed_uploads ? services.parsed_uploads->take(job.id) : nullptr;
  const auto upload = services.store.job_upload(job.id);
  if (!upload) {
    services.store.fail_job(job.id, "upload missing");
    return;
  }
  // The same content may have been stored meanwhile (a deleted-and-reuploaded race): nothing to
  // do.
  if (services.store.find_model(job.model_id)) {
    services.store.mark_job_done(job.id);
    return;
  }
  IngestSettings settings = services.settings.ingest;
  if (job.up_axis) settings.up_axis = parse_up_axis(*job.up_axis);
  const auto analysing = std::chrono::steady_clock::now();
  const IngestProgress progress = [&](double fraction) {
    if (stopping()) throw Abandoned{};
    services.store.set_job_progress(job.id, 0.95 * fraction);
  };
  const ModelAnalysis analysis =
      parsed
          ? ingest_loaded_mesh(*parsed, settings, services.search.comparer(), progress)
          : ingest_mesh(*upload, job.format_hint, settings, services.search.comparer(), progress);
  if (stopping()) throw Abandoned{};
  services.metrics.observe_ingestion_stage("analysis", seconds_since(analysing));
  // Jobs created by an older server carry no geometry: the model gets it on its first request.
  const auto geometry = services.store.job_geometry(job.id);
  const ModelRecord record = model_record(job.model_id, job.name, job.content_hash,
                                          static_cast<std::int64_t>(upload->size()), analysis);
  // Indexed before the commit that shows the job done, so a client that sees "done" finds the
  // model in queries; until the commit lands, queries skip the id (it has no stored descriptor).
  // A shared store's models reach every node's index (this one's too) through its change log,
  // milliseconds after the commit; a worker keeps no index.
  const bool local = !services.store.shared();
  if (local) services.index.insert({record.id, record.name, analysis.signature});
  const auto storing = std::chrono::steady_clock::now();
  try {
    services.store.complete_job(
        job.id, record, *upload, analysis, services.search.comparer().signature_key(),
        geometry ? std::span<const std::byte>(*geometry) : std::span<const std::byte>());
  } catch (...) {
    if (local) services.index.remove(record.id);
    throw;
  }
  services.metrics.observe_ingestion_stage("store", seconds_since(storing));
  const double seconds = seconds_since(started);
  services.metrics.count_ingestion(true, seconds);
  spdlog::info("job {} done: model {} '{}' ({} triangles) in {:.2f} s", job.id, record.id,
               record.name, record.triangles, seconds);
}

}  // namespace

void run_ingestion_job(std::int64_t job_id, std::chrono::duration<double> waited,
                       Services& services, const std::function<bool()>& stopping) {
  const auto job = services.store.find_job(job_id);
  if (!job || job->state == JobState::done || job->state == JobState::failed) return;
  if (job->kind == JobKind::thumbnail) return run_thumbnail_job(*job, services);
  services.metrics.observe_ingestion_stage("queue", waited.count());
  const auto started = std::chrono::steady_clock::now();
  services.store.mark_job_running(job_id);
  try {
    if (job->kind == JobKind::reanalyze) {
      reanalyze(*job, services, stopping);
    } else {
      ingest(*job, services, stopping, started);
    }
  } catch (const Abandoned&) {
    spdlog::info("job {} abandoned; it resumes at the next start or with another worker", job_id);
  } catch (const Error& e) {
    // A shared store that cannot be reached is a pause: the job is not the cause and is claimed
    // again once its lease runs out.
    if (e.code() == ErrorCode::unavailable && services.store.shared()) throw;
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
