#include <gtest/gtest.h>

#include <random>

#include "similarity/sphere_interpolation.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

TEST(SphereInterpolation, NearestMatchesBruteForce) {
  for (int level : {0, 2, 3}) {
    const ViewpointSphere sphere = make_viewpoint_sphere(level);
    const SphereInterpolator interpolator(sphere);
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    for (int k = 0; k < 3000; ++k) {
      const Vec3 d{normal(rng), normal(rng), normal(rng)};
      const auto fast = interpolator.nearest(d);
      const auto exact = nearest_viewpoint(sphere, d);
      // Ties aside, the walk must end at the true nearest viewpoint.
      EXPECT_NEAR(dot(sphere.positions[fast], normalized(d)),
                  dot(sphere.positions[exact], normalized(d)), 1e-12);
    }
  }
}

TEST(SphereInterpolation, BarycentricWeightsAreAPartitionOfUnityAndExactAtViewpoints) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphereInterpolator interpolator(sphere);
  for (std::uint32_t v = 0; v < sphere.size(); v += 37) {
    const BarycentricSample s = interpolator.barycentric(sphere.positions[v]);
    double on_v = 0;
    for (int k = 0; k < 3; ++k) {
      if (s.viewpoints[static_cast<std::size_t>(k)] == v)
        on_v += s.weights[static_cast<std::size_t>(k)];
    }
    EXPECT_NEAR(on_v, 1.0, 1e-5);
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 2000; ++k) {
    const BarycentricSample s = interpolator.barycentric({normal(rng), normal(rng), normal(rng)});
    EXPECT_NEAR(s.weights[0] + s.weights[1] + s.weights[2], 1.0f, 1e-5f);
    for (float w : s.weights) EXPECT_GE(w, 0.0f);
  }
}

TEST(SphereInterpolation, BarycentricIsMoreAccurateThanNearestOnASmoothFunction) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphereInterpolator interpolator(sphere);
  const auto bumps = test::random_bumps(11);
  const auto values = test::sample_sphere(sphere, bumps);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  double error_nearest = 0, error_barycentric = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 d = normalized(Vec3{normal(rng), normal(rng), normal(rng)});
    const double truth = test::bump_value(bumps, d);
    const BarycentricSample s = interpolator.barycentric(d);
    const double blended = s.weights[0] * values[s.viewpoints[0]] +
                           s.weights[1] * values[s.viewpoints[1]] +
                           s.weights[2] * values[s.viewpoints[2]];
    error_nearest += std::pow(values[interpolator.nearest(d)] - truth, 2);
    error_barycentric += std::pow(blended - truth, 2);
  }
  EXPECT_LT(error_barycentric, 0.25 * error_nearest);
}

}  // namespace
}  // namespace vp
