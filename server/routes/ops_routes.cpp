// Operations: liveness and Prometheus metrics.
#include "routes/handlers.h"
#include "routes/responses.h"

namespace vp::server {

Response health(const RouteCall&, Services& services) {
  // Touching the store proves the database answers, not only the process.
  const std::size_t models = services.store.model_count();
  return json_response(200, {{"status", "ok"},
                             {"models", models},
                             {"index_size", services.index.size()},
                             {"queue", services.workers ? services.workers->queued() : 0}});
}

Response metrics(const RouteCall&, Services& services) {
  Gauges gauges;
  gauges.jobs_by_state = services.store.job_counts();
  gauges.models = static_cast<std::int64_t>(services.store.model_count());
  gauges.index_size = static_cast<std::int64_t>(services.index.size());
  gauges.queue_depth = services.workers ? static_cast<std::int64_t>(services.workers->queued()) : 0;
  return binary_response("text/plain; version=0.0.4; charset=utf-8",
                         services.metrics.render(gauges));
}

}  // namespace vp::server
