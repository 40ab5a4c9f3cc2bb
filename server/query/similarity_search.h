#pragma once
// Answering "which stored models look like this one?": the K nearest models by rotation-invariant
// features (FLANN prefilter), each registered exactly (thesis 7.2) with one shared registration
// plan, ranked by the combined D (7.3). `exhaustive` registers against every stored model instead.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "index/feature_index.h"
#include "similarity/dissimilarity.h"
#include "store/store.h"

namespace vp::server {

struct Match {
  std::string id;
  std::string name;
  double d = 0;
  double d_vmi = 0;
  double d_saliency = 0;
  Matrix3 rotation;  ///< turns the match onto the query (the match's sphere at R^T x lands on x)
};

struct QueryDescriptor {
  Descriptor descriptor;         ///< spheres as registration compares them
  std::vector<double> features;  ///< prefilter features
};

class SimilaritySearch {
 public:
  SimilaritySearch(int sphere_level, const SimilaritySettings& similarity_settings,
                   std::size_t prefilter_candidates, Store& store, FeatureIndex& index);

  /// The k best matches, best first. Models with a different sphere size are skipped.
  std::vector<Match> search(const QueryDescriptor& query, std::size_t k, bool exhaustive) const;

  /// A stored model's descriptor; nullopt if absent.
  std::optional<QueryDescriptor> stored(const std::string& id) const;
  /// The descriptor of freshly computed spheres (as the pipeline returns them).
  QueryDescriptor from_spheres(std::span<const double> vmi, std::span<const double> saliency,
                               std::vector<double> features) const;

  const Comparer& comparer() const { return comparer_; }
  std::size_t prefilter_candidates() const { return prefilter_candidates_; }

 private:
  Comparer comparer_;
  std::size_t prefilter_candidates_;
  Store& store_;
  FeatureIndex& index_;
};

}  // namespace vp::server
