#pragma once
// The prefilter: a FLANN k-d tree over the models' rotation-invariant feature vectors, rebuilt from
// the store at start-up and updated in place on insert and delete. Readers share, writers exclude.
#include <cstddef>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace vp::server {

struct Neighbour {
  std::string id;
  double distance = 0;  ///< Euclidean distance between feature vectors
};

class FeatureIndex {
 public:
  FeatureIndex();
  ~FeatureIndex();
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;

  /// Replaces the whole content. All vectors must have one length (throws internal otherwise).
  void rebuild(const std::vector<std::pair<std::string, std::vector<double>>>& rows);
  /// Adds (or replaces) one model's features.
  void insert(const std::string& id, std::span<const double> features);
  /// Removes a model; false if it was not indexed.
  bool remove(const std::string& id);
  /// The k nearest models to `features` (fewer if the index holds fewer), nearest first.
  std::vector<Neighbour> nearest(std::span<const double> features, std::size_t k) const;
  std::size_t size() const;
  std::size_t dimension() const;

 private:
  struct Impl;
  void rebuild_locked();
  std::unique_ptr<Impl> impl_;
  mutable std::shared_mutex mutex_;
};

}  // namespace vp::server
