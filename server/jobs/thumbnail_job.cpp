#include "jobs/thumbnail_job.h"

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "pipeline/ingest.h"

namespace vp::server {

void run_thumbnail_job(const JobRecord& job, Services& services) {
  services.store.mark_job_running(job.id);
  try {
    // The axis is read now, not when the job was made: the latest change wins.
    const auto model = services.store.find_model(job.model_id);
    const auto file = model ? services.store.original_file(model->id) : std::nullopt;
    if (!model || !file) {
      services.store.fail_job(job.id, "the model was deleted");
      return;
    }
    const auto up = parse_up_axis(model->up_axis);
    if (!up) throw Error(ErrorCode::internal, "stored up axis '" + model->up_axis + "'");
    const std::vector<std::uint8_t> png = render_thumbnail_of_file(
        *file, model->format, services.settings.ingest.load, services.store.best_views(model->id),
        *up, services.settings.ingest.thumbnail_size);
    services.store.replace_thumbnail(model->id, png, model->up_axis);
    services.store.mark_job_done(job.id);
    spdlog::info("job {}: thumbnail of model {} drawn with {} up", job.id, model->id,
                 model->up_axis);
  } catch (const std::exception& e) {
    services.store.fail_job(job.id, e.what());
    spdlog::error("job {}: thumbnail of model {} failed: {}", job.id, job.model_id, e.what());
  }
}

}  // namespace vp::server
