#pragma once
// Request counters and latency histograms for /metrics (Prometheus text format 0.0.4), and the
// ingestion's own: outcomes, total time and time per stage; the time of each step of a search.
// Gauges and counts that live elsewhere (jobs by state, models, index size, store errors) are
// passed in when the page is rendered.
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "store/store_errors.h"

namespace vp::server {

struct Gauges {
  std::map<std::string, std::int64_t> jobs_by_state;
  std::int64_t models = 0;
  std::int64_t index_size = 0;
  std::int64_t queue_depth = 0;
  StoreErrorCounts store_errors;
};

class Metrics {
 public:
  /// Upper bounds of the request latency buckets, seconds.
  static constexpr std::array<double, 12> kBuckets{0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                   0.1,   0.25,   0.5,   1,    2.5,   10};
  /// Upper bounds of the ingestion buckets, seconds: a model takes from milliseconds to minutes.
  static constexpr std::array<double, 12> kIngestionBuckets{0.01, 0.05, 0.1, 0.25, 0.5, 1,
                                                            2.5,  5,    10,  30,   60,  300};

  void observe_request(const std::string& route, int status, double seconds);
  void count_ingestion(bool succeeded, double seconds);
  /// One stage of one ingestion: "queue" (waiting for a worker), "analysis" (the pipeline),
  /// "store" (the transaction that writes the model).
  void observe_ingestion_stage(const std::string& stage, double seconds);
  /// One step of one similarity search within its budget: "screen" (the features' nearest and
  /// their screen), "bounds" (the low-band bounds), "scores" (registrations or estimates in
  /// bound order), "registration" (the best estimated registered on the grid).
  void observe_search_step(const std::string& step, double seconds);
  std::string render(const Gauges& gauges) const;

  struct Histogram {
    explicit Histogram(std::span<const double> upper_bounds = kBuckets)
        : bounds(upper_bounds), buckets(upper_bounds.size()) {}
    void add(double seconds);
    std::span<const double> bounds;
    std::vector<std::uint64_t> buckets;  ///< cumulative: observations <= bounds[i]
    std::uint64_t count = 0;
    double sum = 0;
  };

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> latency_;
  std::uint64_t ingested_ = 0;
  std::uint64_t ingestion_failed_ = 0;
  Histogram ingestion_seconds_{kIngestionBuckets};
  std::map<std::string, Histogram> stage_seconds_;
  std::map<std::string, Histogram> search_step_seconds_;
};

}  // namespace vp::server
