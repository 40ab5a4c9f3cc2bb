#include "ops/metrics.h"

#include <sstream>

namespace vp::server {
namespace {

void add(auto& histogram, double seconds) {
  for (std::size_t i = 0; i < Metrics::kBuckets.size(); ++i) {
    if (seconds <= Metrics::kBuckets[i]) ++histogram.buckets[i];
  }
  ++histogram.count;
  histogram.sum += seconds;
}

void write_histogram(std::ostringstream& out, const std::string& name, const std::string& labels,
                     const auto& histogram) {
  const std::string separator = labels.empty() ? "" : ",";
  for (std::size_t i = 0; i < Metrics::kBuckets.size(); ++i) {
    out << name << "_bucket{" << labels << separator << "le=\"" << Metrics::kBuckets[i] << "\"} "
        << histogram.buckets[i] << "\n";
  }
  out << name << "_bucket{" << labels << separator << "le=\"+Inf\"} " << histogram.count << "\n";
  const std::string braces = labels.empty() ? "" : "{" + labels + "}";
  out << name << "_sum" << braces << " " << histogram.sum << "\n";
  out << name << "_count" << braces << " " << histogram.count << "\n";
}

}  // namespace

void Metrics::observe_request(const std::string& route, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, status}];
  add(latency_[route], seconds);
}

void Metrics::count_ingestion(bool succeeded, double seconds) {
  std::lock_guard lock(mutex_);
  ++(succeeded ? ingested_ : ingestion_failed_);
  if (succeeded) add(ingestion_seconds_, seconds);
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
