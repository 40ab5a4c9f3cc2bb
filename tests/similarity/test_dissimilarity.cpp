// The comparer's properties: collection matrices equal pairwise comparisons, normalizations remove
// scales, the SO(3) search finds rotated copies as themselves and is symmetric to the last bit, the
// features bound D from below, and each-own-rotation distances add up as (7.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "common/error.h"
#include "similarity/band_invariants.h"
#include "similarity/dissimilarity.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

std::vector<SphereWeight> three_spheres() {
  return {{SphereKind::vmi, 0.5, 1}, {SphereKind::kullback, 0.3, 1}, {SphereKind::area, 0.2, 1}};
}

// The sum over blocks of `block` entries (0: one block) of their Euclidean distances.
double feature_distance(const std::vector<float>& a, const std::vector<float>& b,
                        std::size_t block = 0) {
  if (block == 0) block = a.size();
  double total = 0;
  for (std::size_t at = 0; at < a.size(); at += block) {
    double sum = 0;
    for (std::size_t i = at; i < at + block; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
    total += std::sqrt(sum);
  }
  return total;
}

TEST(Dissimilarity, CollectionMatricesEqualPairwiseComparisons) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  std::vector<Descriptor> descriptors;
  for (unsigned s = 0; s < 5; ++s) {
    descriptors.push_back(test::synthetic_descriptor(sphere, s, test::random_rotation(s)));
  }
  for (auto search : {RotationSearch::thesis_grid, RotationSearch::so3}) {
    for (bool shared : {false, true}) {
      SimilaritySettings settings;
      settings.registration.search = search;
      settings.shared_rotation = shared;
      settings.weights =
          search == RotationSearch::so3 || !shared ? three_spheres() : thesis_weights(0.4);
      const Comparer comparer(2, settings);
      const DissimilarityMatrices m = dissimilarity_matrices(comparer, descriptors, 2);
      for (std::size_t i = 0; i < descriptors.size(); ++i) {
        EXPECT_EQ(m.d[i][i], 0.0);
        for (std::size_t j = i + 1; j < descriptors.size(); ++j) {
          const Dissimilarity r = comparer.compare(descriptors[i], descriptors[j]);
          EXPECT_NEAR(m.d[i][j], r.d, 1e-6 * r.d);
          EXPECT_NEAR(m.sphere(SphereKind::vmi)[j][i], r.d_vmi, 1e-6 * r.d_vmi);
          EXPECT_NEAR(m.sphere(SphereKind::saliency)[i][j], r.d_saliency, 1e-6 * r.d_saliency);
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
  // In harmonic space: z-scoring drops the mean and leaves unit variance over the sphere.
  std::vector<double> c{3.0, 1.0, -2.0, 0.5}, c40 = c;
  for (auto& v : c40) v *= 40;
  normalize_coefficients(c, ScaleNormalization::sphere_zscore);
  normalize_coefficients(c40, ScaleNormalization::sphere_zscore);
  EXPECT_EQ(c[0], 0.0);
  EXPECT_NEAR(c[1] * c[1] + c[2] * c[2] + c[3] * c[3], 4 * std::acos(-1.0), 1e-12);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c[i], c40[i], 1e-12);
}

// The thesis's raw sum is dominated by whichever sphere has the larger values; normalized, a
// saliency sphere scaled by 1000 (a finer mesh) weighs as much as before.
TEST(Dissimilarity, NormalizedCombinationIgnoresTheSaliencyScale) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  for (auto search : {RotationSearch::so3, RotationSearch::thesis_grid}) {
    const Descriptor a = test::synthetic_descriptor(sphere, 1),
                     b = test::synthetic_descriptor(sphere, 2);
    const Descriptor big_a = test::synthetic_descriptor(sphere, 1, {}, 1000.0);
    const Descriptor big_b = test::synthetic_descriptor(sphere, 2, {}, 1000.0);
    SimilaritySettings settings;
    settings.registration.search = search;
    settings.shared_rotation = search == RotationSearch::so3;
    settings.weights = thesis_weights(0.5);
    const Comparer normalized(2, settings);
    EXPECT_NEAR(normalized.compare(a, b).d, normalized.compare(big_a, big_b).d,
                1e-3 * normalized.compare(a, b).d);
    settings.normalization = ScaleNormalization::none;
    const Comparer raw(2, settings);
    const Dissimilarity r = raw.compare(big_a, big_b);
    EXPECT_GT(r.d_saliency, 100 * r.d_vmi);
  }
}

TEST(Dissimilarity, CollectionMeanDividesEachSphereByItsMeanDistance) {
  DissimilarityMatrices m;
  m.d = {{0, 0}, {0, 0}};
  m.spheres = {{SphereKind::vmi, {{0, 2}, {2, 0}}}, {SphereKind::saliency, {{0, 500}, {500, 0}}}};
  std::vector<SphereWeight> w = thesis_weights(0.5);
  w[0].scale = 2;
  w[1].scale = 500;
  const auto c = combine_distances(m, w, false);
  EXPECT_DOUBLE_EQ(c[0][1], 1.0);
  EXPECT_DOUBLE_EQ(c[1][1], 0.0);
  const auto q = combine_distances(m, w, true);  // sqrt(0.5 * 1 + 0.5 * 1)
  EXPECT_DOUBLE_EQ(q[1][0], 1.0);
}

TEST(So3Dissimilarity, FindsARotatedCopyAsItself) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  for (bool shared : {false, true}) {
    SimilaritySettings settings;
    settings.weights = three_spheres();
    settings.shared_rotation = shared;
    const Comparer comparer(3, settings);
    for (unsigned seed = 0; seed < 5; ++seed) {
      const Matrix3 rotation = test::random_rotation(900 + seed);
      const Descriptor a = test::synthetic_descriptor(sphere, seed);
      const Descriptor turned = test::synthetic_descriptor(sphere, seed, rotation);
      const Descriptor other = test::synthetic_descriptor(sphere, seed + 50, rotation);
      const Dissimilarity same = comparer.compare(a, turned);
      EXPECT_LT(same.d, 0.05 * comparer.compare(a, other).d) << seed;
      // R turns the floating (rotated) copy back onto the fixed one, for every sphere: one
      // rotation when shared, each sphere's own (all near the truth) otherwise.
      EXPECT_LT(rotation_angle_between(same.rotation, transpose(rotation)), 2.0) << seed;
      for (const SphereDistance& s : same.spheres) {
        EXPECT_LT(rotation_angle_between(s.registration.rotation,
                                         shared ? same.rotation : transpose(rotation)),
                  shared ? 1e-4 : 2.0)
            << sphere_name(s.kind);
      }
    }
  }
}

TEST(So3Dissimilarity, IsSymmetricToTheLastBit) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  for (bool shared : {true, false}) {
    SimilaritySettings settings;
    settings.weights = three_spheres();
    settings.shared_rotation = shared;
    const Comparer comparer(2, settings);
    for (unsigned seed = 0; seed < 6; ++seed) {
      const Descriptor a = test::synthetic_descriptor(sphere, 300 + seed);
      const Descriptor b =
          test::synthetic_descriptor(sphere, 400 + seed, test::random_rotation(seed));
      const Dissimilarity ab = comparer.compare(a, b), ba = comparer.compare(b, a);
      EXPECT_EQ(ab.d, ba.d);
      EXPECT_EQ(ab.d_vmi, ba.d_vmi);
      EXPECT_EQ(ab.d_saliency, ba.d_saliency);
      EXPECT_LT(rotation_angle_between(ab.rotation, transpose(ba.rotation)), 1e-4);
    }
  }
}

TEST(So3Dissimilarity, MirrorOptionMatchesMirrorImages) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const Matrix3 mirrored = test::random_rotation(5) * mirror_z();
  const Descriptor a = test::synthetic_descriptor(sphere, 77);
  const Descriptor image = test::synthetic_descriptor(sphere, 77, mirrored);
  SimilaritySettings settings;
  settings.weights = three_spheres();
  const double without = Comparer(3, settings).compare(a, image).d;
  settings.registration.mirror = true;
  const Dissimilarity r = Comparer(3, settings).compare(a, image);
  EXPECT_LT(determinant(r.rotation), 0);
  EXPECT_LT(r.d, 0.2 * without);
  EXPECT_LT(rotation_angle_between(r.rotation, transpose(mirrored)), 2.0);
}

TEST(So3Dissimilarity, EachRotationAddsTheSpheresOwnDistances) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const Descriptor a = test::synthetic_descriptor(sphere, 1),
                   b = test::synthetic_descriptor(sphere, 2);
  SimilaritySettings settings;
  settings.weights = three_spheres();
  settings.shared_rotation = false;
  const Dissimilarity each = Comparer(2, settings).compare(a, b);
  double sum = 0;
  for (const auto& w : three_spheres()) {
    SimilaritySettings alone;
    alone.weights = {{w.kind, 1, 1}};
    const Dissimilarity one = Comparer(2, alone).compare(a, b);
    EXPECT_NEAR(each.find(w.kind)->distance, one.find(w.kind)->distance, 1e-6 * one.d);
    sum += w.weight * one.find(w.kind)->distance;
  }
  EXPECT_NEAR(each.d, sum, 1e-6 * sum);
  // One shared rotation cannot beat each weighted sphere's own.
  settings.shared_rotation = true;
  const Dissimilarity shared = Comparer(2, settings).compare(a, b);
  for (const auto& w : three_spheres()) {
    EXPECT_GE(shared.find(w.kind)->distance, each.find(w.kind)->distance * (1 - 1e-6));
  }
  // The unweighted saliency sphere is reported at the heaviest sphere's (VMI's) rotation.
  const SphereDistance* saliency = each.find(SphereKind::saliency);
  ASSERT_NE(saliency, nullptr);
  EXPECT_LT(rotation_angle_between(saliency->registration.rotation, each.rotation), 1e-4);
  EXPECT_LT(
      rotation_angle_between(each.find(SphereKind::vmi)->registration.rotation, each.rotation),
      1e-4);
}

TEST(So3Dissimilarity, FeaturesBoundTheDissimilarityFromBelow) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  for (bool shared : {true, false}) {
    SimilaritySettings settings;
    settings.weights = three_spheres();
    settings.shared_rotation = shared;
    const Comparer comparer(2, settings);
    // Each sphere on its own rotation: one block per weighted sphere, summed as D sums D_s.
    const std::size_t block = comparer.feature_block();
    EXPECT_EQ(block, shared ? 0 : band_invariant_count(comparer.bands()));
    int informative = 0, tighter = 0;
    for (unsigned seed = 0; seed < 8; ++seed) {
      const Descriptor a = test::synthetic_descriptor(sphere, seed);
      const Descriptor b =
          test::synthetic_descriptor(sphere, seed + 70, test::random_rotation(seed));
      const auto sa = comparer.signature(a), sb = comparer.signature(b);
      const auto fa = comparer.features(sa), fb = comparer.features(sb);
      if (!shared) {
        EXPECT_EQ(fa.size(), 3 * block);
      }
      const double bound = feature_distance(fa, fb, block);
      const double d = comparer.compare(sa, sb).d;
      EXPECT_LE(bound, d * (1 + 1e-6)) << seed;
      if (bound > 0.3 * d) ++informative;
      if (bound > feature_distance(fa, fb) * (1 + 1e-3)) ++tighter;
    }
    EXPECT_GE(informative, 4);  // a bound that is not trivially zero
    if (!shared) {
      EXPECT_GE(tighter, 6);  // the blocks' sum is above the rows' L2
    }
  }
  // Invariance: a rotated copy has (nearly) the features of the original.
  SimilaritySettings settings;
  settings.weights = three_spheres();
  const Comparer comparer(2, settings);
  const auto f = comparer.features(comparer.signature(test::synthetic_descriptor(sphere, 3)));
  const auto g = comparer.features(
      comparer.signature(test::synthetic_descriptor(sphere, 3, test::random_rotation(77))));
  const auto h = comparer.features(comparer.signature(test::synthetic_descriptor(sphere, 90)));
  EXPECT_LT(feature_distance(f, g), 0.05 * feature_distance(f, h));
}

// compare_unless: the whole comparison while D is within reach, and a stop only when D is
// provably beyond it (the spheres registered plus the floors of the others exceed it).
TEST(So3Dissimilarity, CompareUnlessStopsOnlyBeyondReach) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  SimilaritySettings settings;
  settings.weights = three_spheres();
  const Comparer comparer(2, settings);
  for (unsigned seed = 0; seed < 6; ++seed) {
    const auto a = comparer.signature(test::synthetic_descriptor(sphere, seed));
    const auto b = comparer.signature(
        test::synthetic_descriptor(sphere, seed + 40, test::random_rotation(seed)));
    const Dissimilarity full = comparer.compare(a, b);
    SphereFloors none{}, tight{};
    for (const SphereDistance& s : full.spheres) {
      tight[static_cast<std::size_t>(s.kind)] = 0.95 * s.distance;
    }
    // Within reach: exactly compare's answer, whatever the floors.
    for (const SphereFloors* floors : {&none, &tight}) {
      const auto within = comparer.compare_unless(a, b, 1.01 * full.d, *floors);
      ASSERT_TRUE(within.has_value()) << seed;
      EXPECT_DOUBLE_EQ(within->d, full.d);
      EXPECT_TRUE(within->rotation.m == full.rotation.m);
    }
    // Beyond reach: floors that say so before any registration, and none (the registered heaviest
    // sphere alone exceeds a tiny threshold).
    EXPECT_FALSE(comparer.compare_unless(a, b, 0.9 * full.d, tight).has_value());
    EXPECT_FALSE(comparer.compare_unless(a, b, 1e-6 * full.d, none).has_value());
    // Below the floors' sum but above the heaviest sphere's share: registers on and answers.
    EXPECT_TRUE(comparer.compare_unless(a, b, full.d * (1 - 1e-9), none).has_value());
  }
}

TEST(So3Dissimilarity, RefusesSignaturesOfOtherSettings) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  SimilaritySettings settings;
  const Comparer eight(2, settings);
  settings.bands = 5;
  const Comparer five(2, settings);
  const auto s8 = eight.signature(test::synthetic_descriptor(sphere, 1));
  const auto s5 = five.signature(test::synthetic_descriptor(sphere, 1));
  EXPECT_THROW(eight.compare(s8, s5), Error);
  EXPECT_NE(eight.signature_key(), five.signature_key());
  Descriptor missing = test::synthetic_descriptor(sphere, 1);
  missing.spheres.erase(missing.spheres.begin());  // no VMI sphere
  EXPECT_THROW(eight.signature(missing), Error);
  settings.weights = {{SphereKind::vmi, 0, 1}};
  EXPECT_THROW(Comparer(2, settings), Error);  // nothing weighted
}

}  // namespace
}  // namespace vp
