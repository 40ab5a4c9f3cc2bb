#include "index/feature_index.h"

#include <tbb/parallel_for.h>
#include <flann/flann.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "common/error.h"
#include "index/feature_distance.h"

namespace vp::server {

namespace {

// Shards for a few cores to share a scan.
constexpr std::size_t kShards = 4;

struct Shard {
  flann::Index<FeatureL2> index{flann::LinearIndexParams()};
  bool built = false;
  std::size_t size = 0;  // live points
};

}  // namespace

struct FeatureIndex::Shards {
  std::array<Shard, kShards> shard;
};

FeatureIndex::FeatureIndex(std::size_t dimension, std::size_t chunk)
    : dimension_(dimension), chunk_(chunk), shards_(std::make_unique<Shards>()) {
  if (dimension == 0) throw Error(ErrorCode::internal, "feature index of dimension 0");
  if (chunk == 0) throw Error(ErrorCode::internal, "feature index of chunk 0");
}

// Points c chunk .. (c + 1) chunk - 1 go to shard c mod kShards, which numbers its own in order.
std::size_t FeatureIndex::shard_of(std::size_t point) const {
  return point / chunk_ % kShards;
}

std::size_t FeatureIndex::local_of(std::size_t point) const {
  return point / (chunk_ * kShards) * chunk_ + point % chunk_;
}

std::size_t FeatureIndex::point_of(std::size_t shard, std::size_t local) const {
  return (local / chunk_ * kShards + shard) * chunk_ + local % chunk_;
}

FeatureIndex::~FeatureIndex() = default;

void FeatureIndex::add(const float* rows, std::size_t count) {
  // A shard's rows contiguous by chunks: its scan streams through memory (eight shards of every
  // eighth row each took 4.5x the time of one scan, searched one after the other).
  for (std::size_t done = 0; done < count;) {
    const std::size_t point = added_ + done;
    const std::size_t run = std::min(count - done, chunk_ - point % chunk_);
    // FLANN's matrices are of non-const elements; it only reads them.
    const flann::Matrix<float> points(const_cast<float*>(rows + done * dimension_), run,
                                      dimension_);
    Shard& shard = shards_->shard[shard_of(point)];
    if (!shard.built) {
      shard.index.buildIndex(points);
      shard.built = true;
    } else {
      shard.index.addPoints(points);
    }
    shard.size += run;
    done += run;
  }
  added_ += count;
  size_ += count;
}

void FeatureIndex::remove(std::size_t point) {
  Shard& shard = shards_->shard[shard_of(point)];
  shard.index.removePoint(local_of(point));
  --shard.size;
  --size_;
}

void FeatureIndex::rebuild() {
  for (Shard& shard : shards_->shard) {
    if (shard.built) shard.index.buildIndex();
  }
}

std::vector<std::pair<std::size_t, double>> FeatureIndex::nearest(std::span<const float> query,
                                                                  std::size_t count) const {
  if (query.size() != dimension_) {
    throw Error(ErrorCode::internal, "query features of length " + std::to_string(query.size()) +
                                         ", index has " + std::to_string(dimension_));
  }
  count = std::min(count, size_);
  if (count == 0) return {};
  std::vector<float> row(query.begin(), query.end());
  const flann::Matrix<float> asked(row.data(), 1, dimension_);
  // Each shard's `count` nearest (squared distances, point numbers), then the `count` nearest of
  // all: the same as one scan.
  std::array<std::vector<std::pair<float, std::size_t>>, kShards> found;
  tbb::parallel_for(std::size_t{0}, kShards, [&](std::size_t s) {
    const Shard& shard = shards_->shard[s];
    if (!shard.built || shard.size == 0) return;
    std::vector<std::vector<std::size_t>> points;
    std::vector<std::vector<float>> distances;
    // knnSearch only reads the index: concurrent searches are safe under the caller's shared lock.
    shard.index.knnSearch(asked, points, distances, std::min(count, shard.size),
                          flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
    for (std::size_t i = 0; i < points[0].size(); ++i) {
      found[s].emplace_back(distances[0][i], point_of(s, points[0][i]));
    }
  });
  std::vector<std::pair<float, std::size_t>> all;
  for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
  count = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count), all.end());
  std::vector<std::pair<std::size_t, double>> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    out.emplace_back(all[i].second, std::sqrt(static_cast<double>(all[i].first)));
  }
  return out;
}

}  // namespace vp::server
