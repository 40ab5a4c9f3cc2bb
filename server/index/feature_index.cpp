#include "index/feature_index.h"

#include <tbb/parallel_for.h>
#include <flann/flann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/error.h"
#include "index/feature_distance.h"
#include "index/half_float.h"

namespace vp::server {

namespace {

// Shards for a few cores to share a scan.
constexpr std::size_t kShards = 4;

struct Shard {
  flann::LinearIndex<HalfL2> index{flann::LinearIndexParams()};
  bool built = false;
  std::size_t size = 0;  // live points
};

// The binary16 copy of `count` rows of `dimension` floats into `out`; returns the largest
// ||half(x) - x|| of a row (the rounding the scan's distances can be off by, per side).
double to_half(const float* rows, std::size_t count, std::size_t dimension, std::uint16_t* out) {
  double worst = 0;
  for (std::size_t i = 0; i < count; ++i) {
    double error = 0;
    for (std::size_t j = 0; j < dimension; ++j) {
      const float x = rows[i * dimension + j];
      const std::uint16_t h = float_to_half(x);
      out[i * dimension + j] = h;
      const double gap = static_cast<double>(half_to_float(h)) - x;
      error += gap * gap;
    }
    const double row = std::sqrt(error);
    if (!(row <= worst)) worst = row;  // a NaN row gives NaN: nothing is proven then
  }
  return worst;
}

}  // namespace

struct FeatureIndex::Shards {
  std::array<Shard, kShards> shard;
  std::vector<std::unique_ptr<std::uint16_t[]>> runs;  // the rows in binary16, as added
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
    const float* first = rows + done * dimension_;
    auto& halves = shards_->runs.emplace_back(std::make_unique<std::uint16_t[]>(run * dimension_));
    const double rounding = to_half(first, run, dimension_, halves.get());
    if (!(rounding <= rounding_)) {
      rounding_ = std::isnan(rounding) ? std::numeric_limits<double>::infinity() : rounding;
    }
    for (std::size_t i = 0; i < run; ++i) rows_.push_back(first + i * dimension_);
    const flann::Matrix<std::uint16_t> points(halves.get(), run, dimension_);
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

std::vector<std::pair<float, std::size_t>> FeatureIndex::scan(
    const std::vector<std::uint16_t>& query, std::size_t count) const {
  const flann::Matrix<std::uint16_t> asked(const_cast<std::uint16_t*>(query.data()), 1, dimension_);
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
  all.resize(count);
  return all;
}

std::vector<std::pair<std::size_t, double>> FeatureIndex::nearest(std::span<const float> query,
                                                                  std::size_t count) const {
  if (query.size() != dimension_) {
    throw Error(ErrorCode::internal, "query features of length " + std::to_string(query.size()) +
                                         ", index has " + std::to_string(dimension_));
  }
  count = std::min(count, size_);
  if (count == 0) return {};
  std::vector<std::uint16_t> asked(dimension_);
  const double query_rounding = to_half(query.data(), 1, dimension_, asked.data());
  const FeatureL2 l2;
  // The scan ranks by binary16 distances; the nearest of them are scored again on the float rows,
  // a margin more than asked. Every point the scan left out is at least its last distance less
  // both roundings (and the float sums' error) away: once that exceeds the count-th float
  // distance, the answer is the exact one; until then the scan takes four times as many.
  std::size_t fetch = std::min(size_, count + std::max<std::size_t>(count / 8, 16));
  std::vector<std::pair<float, std::size_t>> exact;
  for (;;) {
    const std::vector<std::pair<float, std::size_t>> ranked = scan(asked, fetch);
    exact.clear();
    for (const auto& [half_distance, point] : ranked) {
      exact.emplace_back(l2(rows_[point], query.data(), dimension_), point);
    }
    const std::size_t kept = std::min(count, exact.size());
    std::partial_sort(exact.begin(), exact.begin() + static_cast<std::ptrdiff_t>(kept),
                      exact.end());
    exact.resize(kept);
    if (ranked.size() < fetch || fetch >= size_ || kept == 0) break;  // every live point seen
    const double last = std::sqrt(static_cast<double>(ranked.back().first));
    const double unseen = last - (rounding_ + query_rounding + 1e-5 * last + 1e-6);
    if (unseen > std::sqrt(static_cast<double>(exact.back().first))) break;
    fetch = std::min(size_, fetch * 4);
  }
  std::vector<std::pair<std::size_t, double>> out;
  out.reserve(exact.size());
  for (const auto& [squared, point] : exact) {
    out.emplace_back(point, std::sqrt(static_cast<double>(squared)));
  }
  return out;
}

}  // namespace vp::server
