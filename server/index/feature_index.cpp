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
  explicit Shard(std::size_t blocks) : index(flann::LinearIndexParams(), InterleavedL2(blocks)) {}
  flann::LinearIndex<InterleavedL2> index;
  bool built = false;
  std::size_t size = 0;  // live points
};

// The blocks of a row as the scan interleaves them: the fewest of 1, 2, 4 or 8 that hold them
// (absent ones zero).
std::size_t interleaved_blocks(std::size_t blocks) {
  for (std::size_t lanes : {1, 2, 4, 8}) {
    if (blocks <= lanes) return lanes;
  }
  throw Error(ErrorCode::internal, "feature rows of " + std::to_string(blocks) + " blocks");
}

// The binary16 copy of `count` rows of `dimension` floats in blocks of `block` into `out`,
// interleaved in `lanes` blocks (entry j of block b at j * lanes + b, rows of block * lanes);
// returns the largest ||half(x) - x|| of a row. The scan's block distances are off by at most
// sqrt(blocks) times that per side (the sum of the blocks' roundings, by Cauchy-Schwarz).
double to_half(const float* rows, std::size_t count, std::size_t dimension, std::size_t block,
               std::size_t lanes, std::uint16_t* out) {
  double worst = 0;
  const std::size_t stride = block * lanes;
  for (std::size_t i = 0; i < count; ++i) {
    double error = 0;
    std::uint16_t* row = out + i * stride;
    std::fill(row, row + stride, float_to_half(0.0f));
    for (std::size_t k = 0; k < dimension; ++k) {
      const float x = rows[i * dimension + k];
      const std::uint16_t h = float_to_half(x);
      row[k % block * lanes + k / block] = h;
      const double gap = static_cast<double>(half_to_float(h)) - x;
      error += gap * gap;
    }
    const double rounding = std::sqrt(error);
    if (!(rounding <= worst)) worst = rounding;  // a NaN row gives NaN: nothing is proven then
  }
  return worst;
}

}  // namespace

struct FeatureIndex::Shards {
  explicit Shards(std::size_t lanes)
      : shard{Shard(lanes), Shard(lanes), Shard(lanes), Shard(lanes)} {}
  std::array<Shard, kShards> shard;
  std::vector<std::unique_ptr<std::uint16_t[]>> runs;  // the rows in binary16, as added
};

FeatureIndex::FeatureIndex(std::size_t dimension, std::size_t chunk, std::size_t block)
    : dimension_(dimension), chunk_(chunk), block_(block == 0 ? dimension : block) {
  if (dimension == 0) throw Error(ErrorCode::internal, "feature index of dimension 0");
  if (chunk == 0) throw Error(ErrorCode::internal, "feature index of chunk 0");
  if (dimension % block_ != 0) {
    throw Error(ErrorCode::internal, "feature blocks of " + std::to_string(block_) +
                                         " do not divide rows of " + std::to_string(dimension));
  }
  lanes_ = interleaved_blocks(dimension / block_);
  shards_ = std::make_unique<Shards>(lanes_);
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
    const std::size_t stride = block_ * lanes_;
    auto& halves = shards_->runs.emplace_back(std::make_unique<std::uint16_t[]>(run * stride));
    const double rounding = to_half(first, run, dimension_, block_, lanes_, halves.get());
    if (!(rounding <= rounding_)) {
      rounding_ = std::isnan(rounding) ? std::numeric_limits<double>::infinity() : rounding;
    }
    for (std::size_t i = 0; i < run; ++i) rows_.push_back(first + i * dimension_);
    const flann::Matrix<std::uint16_t> points(halves.get(), run, stride);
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
  const flann::Matrix<std::uint16_t> asked(const_cast<std::uint16_t*>(query.data()), 1,
                                           query.size());
  // Each shard's nearest (distances, point numbers), then the `count` nearest of all. A shard is
  // first asked for a little more than its share of `count` (FLANN keeps a heap of as many as
  // asked: asking each for all `count` took most of a query's first step); every point a shard
  // left out is at least as far as the last it gave, so once the count-th nearest of all is
  // nearer than the last of every shard cut short, the answer is that of one scan. A shard that
  // may hold more is asked again for twice as many.
  std::array<std::vector<std::pair<float, std::size_t>>, kShards> found;
  std::array<std::size_t, kShards> asked_for{};
  std::array<bool, kShards> again{};
  const std::size_t share = count / kShards + count / (2 * kShards) + 32;
  for (std::size_t s = 0; s < kShards; ++s) {
    const Shard& shard = shards_->shard[s];
    again[s] = shard.built && shard.size > 0;
    asked_for[s] = std::min({share, count, shard.size});
  }
  std::vector<std::pair<float, std::size_t>> all;
  for (;;) {
    tbb::parallel_for(std::size_t{0}, kShards, [&](std::size_t s) {
      if (!again[s]) return;
      const Shard& shard = shards_->shard[s];
      std::vector<std::vector<std::size_t>> points;
      std::vector<std::vector<float>> distances;
      // knnSearch only reads the index: concurrent searches are safe under the caller's shared
      // lock.
      shard.index.knnSearch(asked, points, distances, asked_for[s],
                            flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
      found[s].clear();
      for (std::size_t i = 0; i < points[0].size(); ++i) {
        // One block: the kernel's squared distance.
        const float d = lanes_ == 1 ? std::sqrt(distances[0][i]) : distances[0][i];
        found[s].emplace_back(d, point_of(s, points[0][i]));
      }
    });
    all.clear();
    for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
    const std::size_t kept = std::min(count, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kept), all.end());
    all.resize(kept);
    bool complete = true;
    for (std::size_t s = 0; s < kShards; ++s) {
      const Shard& shard = shards_->shard[s];
      // Asked for fewer than it holds and than the scan wants (one asked for `count` has given
      // all it could add).
      const bool cut_short = !found[s].empty() && asked_for[s] < std::min(count, shard.size);
      // Ties at the last distance are asked again too: equal distances order by point number.
      again[s] = cut_short && (kept < count || !(all.back().first < found[s].back().first));
      if (!again[s]) continue;
      complete = false;
      asked_for[s] = std::min({2 * asked_for[s], count, shard.size});
    }
    if (complete) return all;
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
  std::vector<std::uint16_t> asked(block_ * lanes_);
  const double query_rounding = to_half(query.data(), 1, dimension_, block_, lanes_, asked.data());
  const double blocks_root = std::sqrt(static_cast<double>(dimension_ / block_));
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
      exact.emplace_back(block_distance(rows_[point], query.data(), dimension_, block_), point);
    }
    const std::size_t kept = std::min(count, exact.size());
    std::partial_sort(exact.begin(), exact.begin() + static_cast<std::ptrdiff_t>(kept),
                      exact.end());
    exact.resize(kept);
    if (ranked.size() < fetch || fetch >= size_ || kept == 0) break;  // every live point seen
    const double last = ranked.back().first;
    const double unseen = last - (blocks_root * (rounding_ + query_rounding) + 1e-5 * last + 1e-6);
    if (unseen > static_cast<double>(exact.back().first)) break;
    fetch = std::min(size_, fetch * 4);
  }
  std::vector<std::pair<std::size_t, double>> out;
  out.reserve(exact.size());
  for (const auto& [d, point] : exact) out.emplace_back(point, static_cast<double>(d));
  return out;
}

}  // namespace vp::server
