#include "ops/metrics.h"

#include <sstream>

namespace vp::server {
namespace {

void write_histogram(std::ostringstream& out, const std::string& name, const std::string& labels,
                     const Metrics::Histogram& histogram) {
  const std::string separator = labels.empty() ? "" : ",";
  for (std::size_t i = 0; i < histogram.bounds.size(); ++i) {
    out << name << "_bucket{" << labels << separator << "le=\"" << histogram.bounds[i] << "\"} "
        << histogram.buckets[i] << "\n";
  }
  out << name << "_bucket{" << labels << separator << "le=\"+Inf\"} " << histogram.count << "\n";
  const std::string braces = labels.empty() ? "" : "{" + labels + "}";
  out << name << "_sum" << braces << " " << histogram.sum << "\n";
  out << name << "_count" << braces << " " << histogram.count << "\n";
}

}  // namespace

void Metrics::Histogram::add(double seconds) {
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (seconds <= bounds[i]) ++buckets[i];
  }
  ++count;
  sum += seconds;
}

void Metrics::observe_request(const std::string& route, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, status}];
  latency_.try_emplace(route).first->second.add(seconds);
}

void Metrics::count_ingestion(bool succeeded, double seconds) {
  std::lock_guard lock(mutex_);
  ++(succeeded ? ingested_ : ingestion_failed_);
  if (succeeded) ingestion_seconds_.add(seconds);
}

void Metrics::observe_ingestion_stage(const std::string& stage, double seconds) {
  std::lock_guard lock(mutex_);
  stage_seconds_.try_emplace(stage, kIngestionBuckets).first->second.add(seconds);
}

void Metrics::observe_search_step(const std::string& step, double seconds) {
  std::lock_guard lock(mutex_);
  search_step_seconds_.try_emplace(step).first->second.add(seconds);
}

std::string Metrics::render(const Gauges& gauges) const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "# HELP viewpoint_http_requests_total HTTP requests answered, by route and status.\n"
      << "# TYPE viewpoint_http_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    out << "viewpoint_http_requests_total{route=\"" << key.first << "\",status=\"" << key.second
        << "\"} " << count << "\n";
  }
  out << "# HELP viewpoint_http_request_duration_seconds Time from request headers to response.\n"
      << "# TYPE viewpoint_http_request_duration_seconds histogram\n";
  for (const auto& [route, histogram] : latency_) {
    write_histogram(out, "viewpoint_http_request_duration_seconds", "route=\"" + route + "\"",
                    histogram);
  }
  out << "# HELP viewpoint_jobs Ingestion jobs by state.\n# TYPE viewpoint_jobs gauge\n";
  for (const auto& [state, count] : gauges.jobs_by_state) {
    out << "viewpoint_jobs{state=\"" << state << "\"} " << count << "\n";
  }
  out << "# HELP viewpoint_ingestions_total Ingestions finished since start, by outcome.\n"
      << "# TYPE viewpoint_ingestions_total counter\n"
      << "viewpoint_ingestions_total{outcome=\"done\"} " << ingested_ << "\n"
      << "viewpoint_ingestions_total{outcome=\"failed\"} " << ingestion_failed_ << "\n";
  out << "# HELP viewpoint_ingestion_duration_seconds Analysis and storage time of one model.\n"
      << "# TYPE viewpoint_ingestion_duration_seconds histogram\n";
  write_histogram(out, "viewpoint_ingestion_duration_seconds", "", ingestion_seconds_);
  out << "# HELP viewpoint_ingestion_stage_duration_seconds Time of one ingestion stage: queue "
         "(waiting for a worker), analysis (the pipeline), store (writing the model).\n"
      << "# TYPE viewpoint_ingestion_stage_duration_seconds histogram\n";
  for (const char* stage : {"queue", "analysis", "store"}) {
    const auto it = stage_seconds_.find(stage);
    write_histogram(out, "viewpoint_ingestion_stage_duration_seconds",
                    std::string("stage=\"") + stage + "\"",
                    it == stage_seconds_.end() ? Histogram(kIngestionBuckets) : it->second);
  }
  out << "# HELP viewpoint_search_step_duration_seconds Time of one step of a similarity search: "
         "screen (the features' nearest and their screen), bounds (the low-band bounds), scores "
         "(registrations or estimates in bound order), registration (the best estimated "
         "registered).\n"
      << "# TYPE viewpoint_search_step_duration_seconds histogram\n";
  for (const char* step : {"screen", "bounds", "scores", "registration"}) {
    const auto it = search_step_seconds_.find(step);
    write_histogram(out, "viewpoint_search_step_duration_seconds",
                    std::string("step=\"") + step + "\"",
                    it == search_step_seconds_.end() ? Histogram() : it->second);
  }
  const StoreErrorCounts& errors = gauges.store_errors;
  out << "# HELP viewpoint_store_errors_total SQLite failures since start, by kind.\n"
      << "# TYPE viewpoint_store_errors_total counter\n";
  const std::pair<const char*, std::uint64_t> kinds[] = {{"corrupt", errors.corrupt},
                                                         {"io", errors.io},
                                                         {"full", errors.full},
                                                         {"busy", errors.busy},
                                                         {"other", errors.other}};
  for (const auto& [kind, count] : kinds) {
    out << "viewpoint_store_errors_total{kind=\"" << kind << "\"} " << count << "\n";
  }
  out << "# HELP viewpoint_models Stored models.\n# TYPE viewpoint_models gauge\n"
      << "viewpoint_models " << gauges.models << "\n"
      << "# HELP viewpoint_index_size Models in the prefilter index.\n"
      << "# TYPE viewpoint_index_size gauge\nviewpoint_index_size " << gauges.index_size << "\n"
      << "# HELP viewpoint_ingestion_queue_depth Uploads waiting for a worker.\n"
      << "# TYPE viewpoint_ingestion_queue_depth gauge\nviewpoint_ingestion_queue_depth "
      << gauges.queue_depth << "\n";
  return out.str();
}

}  // namespace vp::server
