#include "similarity/dissimilarity.h"

#include <atomic>
#include <cmath>
#include <numeric>
#include <string>
#include <thread>
#include <tuple>

#include "common/error.h"

namespace vp {

namespace {

double off_diagonal_mean(const std::vector<std::vector<double>>& m) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = 0; j < m.size(); ++j) {
      if (i != j) sum += m[i][j], ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0;
}

}  // namespace

std::vector<float> normalized_sphere(std::span<const float> values,
                                     ScaleNormalization normalization) {
  std::vector<float> out(values.begin(), values.end());
  if (out.empty()) return out;
  const double n = static_cast<double>(out.size());
  const double mean = std::accumulate(out.begin(), out.end(), 0.0) / n;
  if (normalization == ScaleNormalization::sphere_mean) {
    // A sphere of zeros (a model no viewpoint tells apart) stays zero.
    if (std::abs(mean) > 0) {
      for (auto& v : out) v = static_cast<float>(v / mean);
    }
  } else if (normalization == ScaleNormalization::sphere_zscore) {
    double variance = 0;
    for (float v : out) variance += (v - mean) * (v - mean);
    const double deviation = std::sqrt(variance / n);
    for (auto& v : out) v = static_cast<float>(deviation > 0 ? (v - mean) / deviation : 0.0);
  }
  return out;
}

Comparer::Comparer(int sphere_level, const SimilaritySettings& settings)
    : settings_(settings), plan_(make_registration_plan(sphere_level, settings.registration)) {
  if (!(settings.alpha >= 0 && settings.alpha <= 1)) {
    throw Error(ErrorCode::invalid_argument, "alpha must be in [0, 1]");
  }
  if (!(settings.collection_scale_vmi > 0 && settings.collection_scale_saliency > 0)) {
    throw Error(ErrorCode::invalid_argument, "collection scales must be positive");
  }
}

Dissimilarity Comparer::compare(const Descriptor& fixed, const Descriptor& floating) const {
  const std::size_t n = plan_->viewpoint_count();
  if (fixed.vmi.size() != n || floating.vmi.size() != n || fixed.saliency.size() != n ||
      floating.saliency.size() != n) {
    throw Error(ErrorCode::invalid_argument,
                "descriptors must have " + std::to_string(n) + " viewpoints to be compared");
  }
  const auto norm = settings_.normalization;
  const auto fv = normalized_sphere(fixed.vmi, norm), gv = normalized_sphere(floating.vmi, norm);
  const auto fs = normalized_sphere(fixed.saliency, norm);
  const auto gs = normalized_sphere(floating.saliency, norm);
  const bool refine = settings_.registration.search == RotationSearch::so3;
  const bool by_collection = norm == ScaleNormalization::collection_mean;
  const double scale_vmi = by_collection ? settings_.collection_scale_vmi : 1.0;
  const double scale_saliency = by_collection ? settings_.collection_scale_saliency : 1.0;

  Dissimilarity result;
  if (settings_.shared_rotation) {
    // The shared rotation minimizes the combination on the scale it is reported on.
    std::vector<float> sv = fv, sg = gv, ss = fs, sgs = gs;
    for (auto& v : sv) v = static_cast<float>(v / scale_vmi);
    for (auto& v : sg) v = static_cast<float>(v / scale_vmi);
    for (auto& v : ss) v = static_cast<float>(v / scale_saliency);
    for (auto& v : sgs) v = static_cast<float>(v / scale_saliency);
    const JointRegistration joint =
        register_jointly(*plan_, sv, sg, ss, sgs, settings_.alpha, refine);
    result.vmi = {joint.distance_a * scale_vmi, joint.rotation, joint.nearest};
    result.saliency = {joint.distance_b * scale_saliency, joint.rotation, joint.nearest};
  } else {
    std::tie(result.vmi, result.saliency) = register_each(*plan_, fv, gv, fs, gs, refine);
  }
  result.d_vmi = result.vmi.distance;
  result.d_saliency = result.saliency.distance;
  result.d = settings_.alpha * result.d_vmi / scale_vmi +
             (1 - settings_.alpha) * result.d_saliency / scale_saliency;  // eq. (7.3)
  return result;
}

DissimilarityMatrices dissimilarity_matrices(const Comparer& comparer,
                                             std::span<const Descriptor> descriptors,
                                             unsigned threads, const PairProgress& progress) {
  const std::size_t m = descriptors.size();
  // Checked here, not in the workers: an exception must not escape a thread.
  for (const auto& d : descriptors) {
    if (d.vmi.size() != comparer.plan().viewpoint_count() || d.saliency.size() != d.vmi.size()) {
      throw Error(ErrorCode::invalid_argument,
                  "descriptors must all have " + std::to_string(comparer.plan().viewpoint_count()) +
                      " viewpoints to be compared");
    }
  }
  DissimilarityMatrices out;
  out.d.assign(m, std::vector<double>(m, 0.0));
  out.d_vmi = out.d;
  out.d_saliency = out.d;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) pairs.emplace_back(i, j);
  }
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < pairs.size();) {
      const auto [i, j] = pairs[k];
      const Dissimilarity r = comparer.compare(descriptors[i], descriptors[j]);
      out.d[i][j] = out.d[j][i] = r.d;
      out.d_vmi[i][j] = out.d_vmi[j][i] = r.d_vmi;
      out.d_saliency[i][j] = out.d_saliency[j][i] = r.d_saliency;
      const std::size_t finished = ++done;
      if (progress) progress(finished, pairs.size());
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  pool.clear();
  if (comparer.settings().normalization == ScaleNormalization::collection_mean) {
    out.d = combine_by_collection_mean(out.d_vmi, out.d_saliency, comparer.settings().alpha);
  }
  return out;
}

std::vector<std::vector<double>> combine_by_collection_mean(
    const std::vector<std::vector<double>>& d_vmi,
    const std::vector<std::vector<double>>& d_saliency, double alpha) {
  VP_CHECK(d_vmi.size() == d_saliency.size());
  const double mean_vmi = off_diagonal_mean(d_vmi), mean_saliency = off_diagonal_mean(d_saliency);
  std::vector<std::vector<double>> d = d_vmi;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      const double v = mean_vmi > 0 ? d_vmi[i][j] / mean_vmi : 0;
      const double s = mean_saliency > 0 ? d_saliency[i][j] / mean_saliency : 0;
      d[i][j] = alpha * v + (1 - alpha) * s;  // eq. (7.3) on the collection's scale
    }
  }
  return d;
}

}  // namespace vp
