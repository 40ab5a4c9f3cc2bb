// Operations: liveness (honest about the store) and Prometheus metrics.
#include "routes/handlers.h"
#include "routes/responses.h"

namespace vp::server {

Response health(const RouteCall&, Services& services) {
  // The probe proves the database answers, on its own connection so a long write does not hold it
  // up; a store that met a corrupt page or an I/O error answers 503 with the reason.
  const std::size_t models = services.store.check_health();
  const StoreErrorCounts errors = services.store.error_counts();
  return json_response(
      200, {{"status", "ok"},
            {"models", models},
            {"index_size", services.index.size()},
            {"queue", services.workers ? services.workers->queued() : 0},
            {"store_errors", errors.corrupt + errors.io + errors.full + errors.busy + errors.other},
            // A store over 2 GiB is checked whole after the start (README).
            {"integrity_check", services.store.background_checks_pending() ? "running" : "done"}});
}

Response metrics(const RouteCall&, Services& services) {
  Gauges gauges;
  gauges.jobs_by_state = services.store.job_counts();
  gauges.models = static_cast<std::int64_t>(services.store.model_count());
  gauges.index_size = static_cast<std::int64_t>(services.index.size());
  gauges.queue_depth = services.workers ? static_cast<std::int64_t>(services.workers->queued()) : 0;
  gauges.store_errors = services.store.error_counts();
  return binary_response("text/plain; version=0.0.4; charset=utf-8",
                         services.metrics.render(gauges));
}

}  // namespace vp::server
