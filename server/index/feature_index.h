#pragma once
// The prefilter's tree: FLANN's k-d tree over feature rows the caller owns (one tree searched
// exactly, so the nearest are the true nearest), points numbered in the order they were added.
// Points are added and removed in place; the tree is rebuilt by FLANN when it has doubled since its
// last build, and by `rebuild` on demand. Not synchronized: ModelIndex guards it.
#include <cstddef>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace vp::server {

class FeatureIndex {
 public:
  explicit FeatureIndex(std::size_t dimension);
  ~FeatureIndex();
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;

  std::size_t dimension() const { return dimension_; }
  /// Adds `count` contiguous rows of `dimension` floats as the next points. The rows must stay
  /// valid and unchanged for as long as the index lives.
  void add(const float* rows, std::size_t count);
  /// Removes a point (its number stays taken).
  void remove(std::size_t point);
  /// Rebuilds a balanced tree over the points not removed.
  void rebuild();
  /// The `count` nearest points to `query` (#dimension), nearest first, with their Euclidean
  /// distances.
  std::vector<std::pair<std::size_t, double>> nearest(std::span<const float> query,
                                                      std::size_t count) const;
  /// Points added and not removed.
  std::size_t size() const { return size_; }

 private:
  struct Tree;
  std::size_t dimension_;
  std::size_t size_ = 0;
  std::unique_ptr<Tree> tree_;
};

}  // namespace vp::server
