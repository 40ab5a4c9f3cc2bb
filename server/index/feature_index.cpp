#include "index/feature_index.h"

#include <flann/flann.hpp>
#include <mutex>

#include "common/error.h"

namespace vp::server {

struct FeatureIndex::Impl {
  using Index = flann::Index<flann::L2<float>>;
  std::size_t dimension = 0;
  // FLANN keeps pointers into the rows it is given, so every row owns stable storage until the next
  // full rebuild.
  std::vector<std::unique_ptr<float[]>> rows;
  std::vector<std::string> ids;  // point index -> model id ("" once removed)
  std::unordered_map<std::string, std::size_t> point_of;
  std::size_t removed = 0;
  std::unique_ptr<Index> index;

  std::unique_ptr<float[]> make_row(std::span<const double> features) const {
    auto row = std::make_unique<float[]>(dimension);
    for (std::size_t i = 0; i < dimension; ++i) row[i] = static_cast<float>(features[i]);
    return row;
  }
};

namespace {

void check_dimension(std::size_t& dimension, std::size_t size) {
  if (size == 0) throw Error(ErrorCode::internal, "empty feature vector");
  if (dimension == 0) dimension = size;
  if (size != dimension) {
    throw Error(ErrorCode::internal, "feature vector of length " + std::to_string(size) +
                                         " in an index of dimension " + std::to_string(dimension));
  }
}

}  // namespace

FeatureIndex::FeatureIndex() : impl_(std::make_unique<Impl>()) {}
FeatureIndex::~FeatureIndex() = default;

void FeatureIndex::rebuild(const std::vector<std::pair<std::string, std::vector<double>>>& rows) {
  std::unique_lock lock(mutex_);
  auto fresh = std::make_unique<Impl>();
  for (const auto& [id, features] : rows) {
    check_dimension(fresh->dimension, features.size());
    fresh->point_of[id] = fresh->ids.size();
    fresh->ids.push_back(id);
    fresh->rows.push_back(fresh->make_row(features));
  }
  impl_ = std::move(fresh);
  rebuild_locked();
}

void FeatureIndex::rebuild_locked() {
  Impl& s = *impl_;
  // Compact away removed points, then build one tree over contiguous data.
  std::vector<std::unique_ptr<float[]>> rows;
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < s.ids.size(); ++i) {
    if (s.ids[i].empty()) continue;
    ids.push_back(s.ids[i]);
    rows.push_back(std::move(s.rows[i]));
  }
  s.rows = std::move(rows);
  s.ids = std::move(ids);
  s.point_of.clear();
  for (std::size_t i = 0; i < s.ids.size(); ++i) s.point_of[s.ids[i]] = i;
  s.removed = 0;
  s.index.reset();
  if (s.ids.empty()) return;
  s.index = std::make_unique<Impl::Index>(flann::KDTreeSingleIndexParams(12));
  // addPoints one by one keeps FLANN pointing at our own row storage; the first call builds.
  flann::Matrix<float> first(s.rows[0].get(), 1, s.dimension);
  s.index->buildIndex(first);
  for (std::size_t i = 1; i < s.rows.size(); ++i) {
    s.index->addPoints(flann::Matrix<float>(s.rows[i].get(), 1, s.dimension), 1e9f);
  }
  s.index->buildIndex();
}

void FeatureIndex::insert(const std::string& id, std::span<const double> features) {
  std::unique_lock lock(mutex_);
  Impl& s = *impl_;
  check_dimension(s.dimension, features.size());
  if (const auto it = s.point_of.find(id); it != s.point_of.end()) {
    s.index->removePoint(it->second);
    s.ids[it->second].clear();
    s.point_of.erase(it);
    ++s.removed;
  }
  s.point_of[id] = s.ids.size();
  s.ids.push_back(id);
  s.rows.push_back(s.make_row(features));
  if (!s.index) {
    rebuild_locked();
    return;
  }
  // FLANN rebuilds its tree itself once the points grow past twice the size of the last build.
  s.index->addPoints(flann::Matrix<float>(s.rows.back().get(), 1, s.dimension), 2.0f);
}

bool FeatureIndex::remove(const std::string& id) {
  std::unique_lock lock(mutex_);
  Impl& s = *impl_;
  const auto it = s.point_of.find(id);
  if (it == s.point_of.end()) return false;
  s.index->removePoint(it->second);
  s.ids[it->second].clear();
  s.point_of.erase(it);
  ++s.removed;
  // Removed points still cost search time; compact once they are a quarter of the tree.
  if (s.removed * 4 > s.ids.size()) rebuild_locked();
  return true;
}

std::vector<Neighbour> FeatureIndex::nearest(std::span<const double> features,
                                             std::size_t k) const {
  std::shared_lock lock(mutex_);
  const Impl& s = *impl_;
  const std::size_t live = s.point_of.size();
  if (!s.index || live == 0 || k == 0) return {};
  if (features.size() != s.dimension) {
    throw Error(ErrorCode::internal, "query features of length " + std::to_string(features.size()) +
                                         ", index has " + std::to_string(s.dimension));
  }
  std::vector<float> query(features.begin(), features.end());
  const std::size_t count = std::min(k, live);
  std::vector<std::vector<std::size_t>> indices;
  std::vector<std::vector<float>> distances;
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED);
  // knnSearch only reads the tree; FLANN's const search is safe under a shared lock.
  s.index->knnSearch(flann::Matrix<float>(query.data(), 1, s.dimension), indices, distances, count,
                     params);
  std::vector<Neighbour> result;
  for (std::size_t i = 0; i < indices[0].size(); ++i) {
    const std::size_t point = indices[0][i];
    if (point >= s.ids.size() || s.ids[point].empty()) continue;
    result.push_back({s.ids[point], std::sqrt(static_cast<double>(distances[0][i]))});
  }
  return result;
}

std::size_t FeatureIndex::size() const {
  std::shared_lock lock(mutex_);
  return impl_->point_of.size();
}

std::size_t FeatureIndex::dimension() const {
  std::shared_lock lock(mutex_);
  return impl_->dimension;
}

}  // namespace vp::server
