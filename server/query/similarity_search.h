#pragma once
// Answering "which stored models look like this one?": the K nearest models by rotation-invariant
// features (FLANN prefilter over lower bounds of D), each registered over SO(3) on its harmonic
// signature (thesis 7.2 generalized), ranked by the combined D (7.3). `exhaustive` registers
// against every stored model instead.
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
  HarmonicSignature signature;  ///< what registration compares
  std::vector<float> features;  ///< prefilter features (lower bounds of D)
};

class SimilaritySearch {
 public:
  SimilaritySearch(int sphere_level, const SimilaritySettings& similarity_settings,
                   std::size_t prefilter_candidates, Store& store, FeatureIndex& index);

  /// The k best matches, best first.
  std::vector<Match> search(const QueryDescriptor& query, std::size_t k, bool exhaustive) const;

  /// A stored model's query form; nullopt if it has no descriptor (yet).
  std::optional<QueryDescriptor> stored(const std::string& id) const;
  /// The query form of a signature made by this search's comparer.
  QueryDescriptor from_signature(HarmonicSignature signature) const;

  const Comparer& comparer() const { return comparer_; }
  std::size_t prefilter_candidates() const { return prefilter_candidates_; }

 private:
  Comparer comparer_;
  std::string signature_key_;
  std::size_t prefilter_candidates_;
  Store& store_;
  FeatureIndex& index_;
};

/// Brings the store in line with the comparer at start-up: signatures made under other settings
/// are made again from their descriptor records, the index is rebuilt from the signatures, and
/// models without a record (stored before the schema's version 3) get a reanalysis job each
/// unless one is pending. Returns the new jobs' ids.
std::vector<std::int64_t> prepare_index(Store& store, FeatureIndex& index,
                                        const Comparer& comparer);

/// The features as the index holds them.
std::vector<double> index_features(std::span<const float> features);

}  // namespace vp::server
