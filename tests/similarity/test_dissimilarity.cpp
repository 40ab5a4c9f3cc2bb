#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "similarity/dissimilarity.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

Descriptor synthetic_descriptor(const ViewpointSphere& sphere, unsigned seed,
                                double saliency_scale) {
  Descriptor d;
  d.settings.viewpoints = sphere.size();
  d.vmi = test::sample_sphere(sphere, test::random_bumps(seed), test::random_rotation(seed));
  d.saliency =
      test::sample_sphere(sphere, test::random_bumps(seed + 100, 4), test::random_rotation(seed));
  for (auto& v : d.saliency) v = static_cast<float>(v * saliency_scale);
  return d;
}

TEST(Dissimilarity, CollectionMatricesEqualPairwiseComparisons) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  std::vector<Descriptor> descriptors;
  for (unsigned s = 0; s < 5; ++s) descriptors.push_back(synthetic_descriptor(sphere, s, 1.0));
  for (auto search : {RotationSearch::thesis_grid, RotationSearch::so3}) {
    for (auto interpolation : {Interpolation::nearest, Interpolation::barycentric}) {
      SimilaritySettings settings;
      settings.registration.search = search;
      settings.registration.interpolation = interpolation;
      const Comparer comparer(2, settings);
      const DissimilarityMatrices m = dissimilarity_matrices(comparer, descriptors, 2);
      for (std::size_t i = 0; i < descriptors.size(); ++i) {
        EXPECT_EQ(m.d[i][i], 0.0);
        for (std::size_t j = i + 1; j < descriptors.size(); ++j) {
          const Dissimilarity r = comparer.compare(descriptors[i], descriptors[j]);
          EXPECT_NEAR(m.d[i][j], r.d, 1e-4 * r.d);
          EXPECT_NEAR(m.d_vmi[j][i], r.d_vmi, 1e-4 * r.d_vmi);
          EXPECT_NEAR(m.d_saliency[i][j], r.d_saliency, 1e-4 * r.d_saliency);
        }
      }
    }
  }
}

TEST(Dissimilarity, SphereNormalizationsRemoveTheScale) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const auto values = test::sample_sphere(sphere, test::random_bumps(3));
  std::vector<float> scaled = values;
  for (auto& v : scaled) v *= 40.0f;
  for (auto n : {ScaleNormalization::sphere_mean, ScaleNormalization::sphere_zscore}) {
    const auto a = normalized_sphere(values, n), b = normalized_sphere(scaled, n);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << i;
  }
  const auto z = normalized_sphere(values, ScaleNormalization::sphere_zscore);
  const double mean = std::accumulate(z.begin(), z.end(), 0.0) / static_cast<double>(z.size());
  double variance = 0;
  for (float v : z) variance += (v - mean) * (v - mean);
  EXPECT_NEAR(mean, 0, 1e-5);
  EXPECT_NEAR(variance / static_cast<double>(z.size()), 1, 1e-4);
  EXPECT_EQ(normalized_sphere(values, ScaleNormalization::none), values);
}

// The thesis's raw sum is dominated by whichever sphere has the larger values; normalized, a
// saliency sphere scaled by 1000 (a finer mesh) weighs as much as before.
TEST(Dissimilarity, NormalizedCombinationIgnoresTheSaliencyScale) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const Descriptor a = synthetic_descriptor(sphere, 1, 1.0),
                   b = synthetic_descriptor(sphere, 2, 1.0);
  const Descriptor big_a = synthetic_descriptor(sphere, 1, 1000.0);
  const Descriptor big_b = synthetic_descriptor(sphere, 2, 1000.0);
  SimilaritySettings settings;
  settings.normalization = ScaleNormalization::sphere_zscore;
  const Comparer normalized(2, settings);
  EXPECT_NEAR(normalized.compare(a, b).d, normalized.compare(big_a, big_b).d,
              1e-3 * normalized.compare(a, b).d);
  settings.normalization = ScaleNormalization::none;
  const Comparer raw(2, settings);
  const Dissimilarity r = raw.compare(big_a, big_b);
  EXPECT_GT(r.d_saliency, 100 * r.d_vmi);
  // Collection scales: the combined matrix is alpha * D_vmi / mean + (1 - alpha) * D_sal / mean.
  const std::vector<std::vector<double>> dv{{0, 2}, {2, 0}}, ds{{0, 500}, {500, 0}};
  const auto c = combine_by_collection_mean(dv, ds, 0.5);
  EXPECT_DOUBLE_EQ(c[0][1], 1.0);
  EXPECT_DOUBLE_EQ(c[1][1], 0.0);
}

}  // namespace
}  // namespace vp
