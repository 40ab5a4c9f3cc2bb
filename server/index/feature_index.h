#pragma once
// The prefilter's index: FLANN's linear (exact) index over feature rows the caller owns, in shards
// searched in parallel (points dealt to them in chunks), numbered in the order they were added,
// on a vectorized squared distance (index/feature_distance.h). The scan reads a binary16 copy of
// the rows (half the bytes of a pass bound by memory); its nearest are scored again on the float
// rows, and the scan widened until the rounding provably cannot have left one out: the answers are
// the float rows' exact nearest.
// Distances are the block distance of index/feature_distance.h (the Euclidean one for rows of
// one block).
// In the features' 44 dimensions no tree prunes: FLANN's exact k-d tree took 2.3x the time of one
// linear scan for the 1 025 nearest of 100 000 synthetic models' features, and of 1 000 000
// (README). Points are added and removed in place; `rebuild` drops removed points from the scans.
// Not synchronized: ModelIndex guards it.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace vp::server {

class FeatureIndex {
 public:
  /// Points are dealt to the shards in runs of `chunk` (the caller's rows are contiguous by such
  /// runs: ModelIndex's blocks). Rows are made of blocks of `block` floats (0: one block, the
  /// Euclidean distance), which must divide `dimension`.
  explicit FeatureIndex(std::size_t dimension, std::size_t chunk = 4096, std::size_t block = 0);
  ~FeatureIndex();
  FeatureIndex(const FeatureIndex&) = delete;
  FeatureIndex& operator=(const FeatureIndex&) = delete;

  std::size_t dimension() const { return dimension_; }
  /// Adds `count` contiguous rows of `dimension` floats as the next points. The rows must stay
  /// valid and unchanged for as long as the index lives.
  void add(const float* rows, std::size_t count);
  /// Removes a point (its number stays taken).
  void remove(std::size_t point);
  /// Compacts the shards over the points not removed (numbers are kept).
  void rebuild();
  /// The `count` nearest points to `query` (#dimension), nearest first, with their distances.
  std::vector<std::pair<std::size_t, double>> nearest(std::span<const float> query,
                                                      std::size_t count) const;
  /// Points added and not removed.
  std::size_t size() const { return size_; }
  /// Bytes of its binary16 rows and row pointers (not FLANN's point lists).
  std::size_t memory_bytes() const {
    return added_ * (block_ * lanes_ * sizeof(std::uint16_t) + sizeof(const float*));
  }

 private:
  struct Shards;
  std::size_t shard_of(std::size_t point) const;
  std::size_t local_of(std::size_t point) const;  // its number in its shard
  std::size_t point_of(std::size_t shard, std::size_t local) const;
  // The `count` nearest of the binary16 scan, by distance (then point number).
  std::vector<std::pair<float, std::size_t>> scan(const std::vector<std::uint16_t>& query,
                                                  std::size_t count) const;

  std::size_t dimension_;
  std::size_t chunk_;
  std::size_t block_;               // floats per block (dimension_ for one)
  std::size_t lanes_ = 1;           // blocks of the scan's interleaved rows (feature_distance.h)
  std::size_t size_ = 0;            // live points
  std::size_t added_ = 0;           // points ever added: the next point's number
  std::vector<const float*> rows_;  // each point's float row (the caller's)
  double rounding_ = 0;             // the largest ||half(row) - row|| of any point added
  std::unique_ptr<Shards> shards_;
};

}  // namespace vp::server
