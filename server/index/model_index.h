#pragma once
// The in-memory descriptor index: for every stored model its name, the harmonic signature that
// registration compares and the prefilter's features, beside FLANN's index over the features.
// Loaded from the store at start-up, updated on insert and delete; the query path reads only this,
// never the store. Readers share a lock, writers exclude; a query copies out what it needs and
// registers without holding it.
//
// Memory: the signatures of one comparer share one layout (spheres, bands), so each model is a
// fixed stride of coefficients in blocks of stable addresses (float32, or binary16 when compact:
// half the bytes, retrieval scores within 0.05 points, see README), its features a row the
// prefilter points into.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "index/feature_index.h"
#include "similarity/dissimilarity.h"

namespace vp::server {

enum class CoefficientPrecision { float32, half };
/// "float32", "half".
const char* to_string(CoefficientPrecision precision);

/// One model as the index holds it.
struct IndexedModel {
  std::string id;
  std::string name;
  HarmonicSignature signature;  ///< of the index's comparer
};

/// A model near a query: what a query registers, with its prefilter bound.
struct Candidate {
  std::string id;
  std::string name;
  double bound = 0;  ///< the features' distance to the query's (feature_distance.h), <= D
  HarmonicSignature signature;
};

/// A second order on the prefilter's nearest models (e.g. query/grid_screen.h): values, smaller
/// first, of 1..`batch` models at once from their features rows and, one model after the other,
/// the first `terms` coefficients of each of `spheres`. Called from several threads at once.
struct CandidateScreen {
  std::vector<SphereKind> spheres;
  std::size_t terms = 0;
  std::size_t batch = 1;
  std::function<void(std::span<const float* const> features, std::span<const float> low,
                     std::span<double> values)>
      value;
};

/// What ModelIndex::screened keeps, and what the features say of every model it does not.
struct ScreenedCandidates {
  std::vector<Candidate> kept;  ///< smallest screen value first (nearest by features if none)
  double rest = 0;              ///< the least feature distance of a model not kept (inf: none)
};

class ModelIndex {
 public:
  /// An index of the signatures of `comparer` (its spheres, bands, normalization, features).
  explicit ModelIndex(const Comparer& comparer,
                      CoefficientPrecision precision = CoefficientPrecision::float32);
  ~ModelIndex();
  ModelIndex(const ModelIndex&) = delete;
  ModelIndex& operator=(const ModelIndex&) = delete;

  /// Adds (or replaces) a model; its features are those of the signature as held. Throws
  /// invalid_argument for a signature of another layout.
  void insert(IndexedModel model);
  /// Adds many at once (start-up): one lock, the prefilter extended once.
  void insert(std::vector<IndexedModel> models);
  /// Removes a model; false if it was not indexed.
  bool remove(const std::string& id);
  /// Compacts the prefilter over the models not removed (after loading).
  void rebalance();

  std::size_t size() const;
  CoefficientPrecision precision() const { return precision_; }
  /// Bytes held for signatures, features (and the prefilter's binary16 copy), names and ids (not
  /// FLANN's point lists).
  std::size_t memory_bytes() const;

  /// A signature rounded as the index holds signatures (unchanged in float32), so a query
  /// compares on the same footing as stored models: the same content gives D = 0.
  HarmonicSignature as_held(HarmonicSignature signature) const;
  /// A model's name and signature as held (rounded when compact).
  std::optional<IndexedModel> find(const std::string& id) const;
  /// The `count` models with the nearest features, nearest first, with their signatures.
  std::vector<Candidate> nearest(std::span<const float> features, std::size_t count) const;
  /// The `count` models with the nearest features and, of those, the `keep` with the smallest
  /// screen value, smallest first (ties to the nearer by features); all of them, nearest by
  /// features first, when there are no more than `keep`.
  ScreenedCandidates screened(std::span<const float> features, std::size_t count, std::size_t keep,
                              const CandidateScreen& screen) const;
  /// Every model's id.
  std::vector<std::string> ids() const;

 private:
  struct Slot {
    std::string id;  // empty once removed
    std::string name;
  };
  static constexpr std::size_t kBlockSlots = 4096;

  void insert_locked(IndexedModel& model, std::span<const float> features);
  void remove_locked(std::size_t slot);
  void compact_locked();
  std::byte* coefficients_of(std::size_t slot) const;
  float* features_of(std::size_t slot) const;
  HarmonicSignature signature_of(std::size_t slot) const;
  // Coefficients [from, from + count) of a slot as floats (widened when compact).
  void copy_coefficients(std::size_t slot, std::size_t from, std::size_t count, float* to) const;
  void check(const IndexedModel& model) const;

  Comparer comparer_;  // the features
  // The layout every signature shares.
  int bands_ = 0;
  std::size_t viewpoints_ = 0;
  ScaleNormalization normalization_ = ScaleNormalization::sphere_zscore;
  std::vector<SphereKind> kinds_;
  std::size_t coefficient_count_ = 0;
  std::size_t dimension_ = 0;
  std::size_t sphere_features_ = 0;  // Comparer::feature_block: the prefilter distance's blocks
  CoefficientPrecision precision_;
  std::size_t coefficient_bytes_ = 0;  // per slot

  mutable std::shared_mutex mutex_;
  std::vector<Slot> slots_;  // slot = point number in the prefilter
  std::vector<std::unique_ptr<std::byte[]>> coefficient_blocks_;
  std::vector<std::unique_ptr<float[]>> feature_blocks_;
  std::unordered_map<std::string, std::size_t> slot_of_;
  std::size_t removed_ = 0;
  std::unique_ptr<FeatureIndex> prefilter_;
};

}  // namespace vp::server
