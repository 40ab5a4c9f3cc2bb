#include "index/feature_index.h"

#include <flann/flann.hpp>

#include <cmath>

#include "common/error.h"

namespace vp::server {

// One randomized k-d tree searched without a check limit is exact (FLANN's getExactNeighbors);
// unlike the single-index tree, it takes added points without rebuilding.
struct FeatureIndex::Tree {
  flann::Index<flann::L2<float>> index{flann::KDTreeIndexParams(1)};
  bool built = false;
};

FeatureIndex::FeatureIndex(std::size_t dimension)
    : dimension_(dimension), tree_(std::make_unique<Tree>()) {
  if (dimension == 0) throw Error(ErrorCode::internal, "feature index of dimension 0");
}

FeatureIndex::~FeatureIndex() = default;

void FeatureIndex::add(const float* rows, std::size_t count) {
  if (count == 0) return;
  // FLANN's matrices are of non-const elements; it only reads them.
  const flann::Matrix<float> points(const_cast<float*>(rows), count, dimension_);
  if (!tree_->built) {
    tree_->index.buildIndex(points);
    tree_->built = true;
  } else {
    // FLANN rebuilds the whole tree once the points have doubled since its last build.
    tree_->index.addPoints(points, 2.0f);
  }
  size_ += count;
}

void FeatureIndex::remove(std::size_t point) {
  tree_->index.removePoint(point);
  --size_;
}

void FeatureIndex::rebuild() {
  if (tree_->built && size_ > 0) tree_->index.buildIndex();
}

std::vector<std::pair<std::size_t, double>> FeatureIndex::nearest(std::span<const float> query,
                                                                  std::size_t count) const {
  if (query.size() != dimension_) {
    throw Error(ErrorCode::internal, "query features of length " + std::to_string(query.size()) +
                                         ", index has " + std::to_string(dimension_));
  }
  count = std::min(count, size_);
  if (!tree_->built || count == 0) return {};
  std::vector<float> row(query.begin(), query.end());
  std::vector<std::vector<std::size_t>> points;
  std::vector<std::vector<float>> distances;
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED);
  // knnSearch only reads the tree: concurrent searches are safe under the caller's shared lock.
  tree_->index.knnSearch(flann::Matrix<float>(row.data(), 1, dimension_), points, distances, count,
                         params);
  std::vector<std::pair<std::size_t, double>> out;
  out.reserve(points[0].size());
  for (std::size_t i = 0; i < points[0].size(); ++i) {
    out.emplace_back(points[0][i], std::sqrt(static_cast<double>(distances[0][i])));
  }
  return out;
}

}  // namespace vp::server
