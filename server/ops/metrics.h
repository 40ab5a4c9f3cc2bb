#pragma once
// Request counters and latency histograms for /metrics (Prometheus text format 0.0.4). Gauges that
// live elsewhere (jobs by state, models, index size) are passed in when the page is rendered.
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace vp::server {

struct Gauges {
  std::map<std::string, std::int64_t> jobs_by_state;
  std::int64_t models = 0;
  std::int64_t index_size = 0;
  std::int64_t queue_depth = 0;
};

class Metrics {
 public:
  /// Upper bounds of the latency buckets, seconds.
  static constexpr std::array<double, 12> kBuckets{0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                   0.1,   0.25,   0.5,   1,    2.5,   10};

  void observe_request(const std::string& route, int status, double seconds);
  void count_ingestion(bool succeeded, double seconds);
  std::string render(const Gauges& gauges) const;

 private:
  struct Histogram {
    std::array<std::uint64_t, kBuckets.size()> buckets{};
    std::uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> latency_;
  std::uint64_t ingested_ = 0;
  std::uint64_t ingestion_failed_ = 0;
  Histogram ingestion_seconds_;
};

}  // namespace vp::server
