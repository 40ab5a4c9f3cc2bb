#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/error.h"
#include "similarity/registration.h"
#include "synthetic_spheres.h"

namespace vp {
namespace {

// Median registered distance over a few unrelated functions: the scale "nearly 0" is judged on.
double unrelated_distance(const RegistrationPlan& plan, const ViewpointSphere& sphere) {
  std::vector<double> d;
  for (unsigned s = 0; s < 5; ++s) {
    const auto f = test::sample_sphere(sphere, test::random_bumps(100 + s));
    const auto g = test::sample_sphere(sphere, test::random_bumps(200 + s));
    d.push_back(register_spheres(plan, f, g).distance);
  }
  std::sort(d.begin(), d.end());
  return d[d.size() / 2];
}

TEST(ThesisGrid, HasTheThesisParameters) {
  const auto grid = thesis_rotation_grid(5, false);
  EXPECT_EQ(grid.size(), 72u * 37u);  // theta 0..355, phi 0..180
  EXPECT_DOUBLE_EQ(grid.front().theta_degrees, 0);
  EXPECT_DOUBLE_EQ(grid.back().theta_degrees, 355);
  EXPECT_DOUBLE_EQ(grid.back().phi_degrees, 180);
  EXPECT_EQ(thesis_rotation_grid(5, true).size(), 2u * 72u * 37u);
  for (const auto& g : grid) EXPECT_NEAR(determinant(g.matrix), 1.0, 1e-12);
}

TEST(Registration, DistanceToItselfIsZero) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const auto plan = make_registration_plan(3, {});
  const auto f = test::sample_sphere(sphere, test::random_bumps(1));
  const Registration r = register_spheres(*plan, f, f);
  EXPECT_EQ(r.distance, 0.0);
}

TEST(Registration, RecoversAThesisGridRotation) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  for (auto interpolation : {Interpolation::nearest, Interpolation::barycentric}) {
    RegistrationSettings settings;
    settings.interpolation = interpolation;
    const auto plan = make_registration_plan(3, settings);
    const double unrelated = unrelated_distance(*plan, sphere);
    for (auto [theta, phi] :
         {std::pair{40.0, 65.0}, std::pair{215.0, 130.0}, std::pair{90.0, 15.0}}) {
      // The floating sphere is the fixed one rotated by R0; registration must apply R0^T = R_Z R_Y.
      const Matrix3 expected = thesis_rotation(theta, phi);
      const auto bumps = test::random_bumps(42);
      const auto fixed = test::sample_sphere(sphere, bumps);
      const auto floating = test::sample_sphere(sphere, bumps, transpose(expected));
      const Registration r = register_spheres(*plan, fixed, floating);
      EXPECT_LT(r.distance, 0.1 * unrelated) << theta << " " << phi;
      EXPECT_LT(rotation_angle_between(r.rotation, expected), 10.5) << theta << " " << phi;
    }
  }
}

TEST(Registration, SharedRotationAlignsBothDescriptors) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  RegistrationSettings settings;
  settings.search = RotationSearch::thesis_grid;
  settings.interpolation = Interpolation::barycentric;
  const auto plan = make_registration_plan(2, settings);
  const Matrix3 rotation = thesis_rotation(60, 35);
  const auto a = test::random_bumps(1), b = test::random_bumps(2);
  const auto fa = test::sample_sphere(sphere, a), fb = test::sample_sphere(sphere, b);
  const auto ga = test::sample_sphere(sphere, a, transpose(rotation)),
             gb = test::sample_sphere(sphere, b, transpose(rotation));
  const JointRegistration joint = register_jointly(*plan, fa, ga, fb, gb, 0.5);
  EXPECT_LT(rotation_angle_between(joint.rotation, rotation), 1e-6);
  // Both descriptors are aligned by the one rotation: each distance is near zero on its own scale.
  const auto unrelated_a = test::sample_sphere(sphere, test::random_bumps(3), rotation);
  EXPECT_LT(joint.distance_a, 0.1 * register_spheres(*plan, fa, unrelated_a).distance);
  EXPECT_LT(joint.distance_b, 0.1 * register_spheres(*plan, fb, unrelated_a).distance);
}

// The naive search the plan must reproduce: every grid rotation, every nearest viewpoint looked up
// anew, the squared distances summed in double. The lookup is the interpolator's (it matches brute
// force, and breaks the exact ties of symmetric rotations the same way as the plan).
std::vector<double> naive_squared_distances(const SphereInterpolator& sphere,
                                            const std::vector<GridRotation>& grid,
                                            const std::vector<float>& fixed,
                                            const std::vector<float>& floating) {
  std::vector<double> out;
  for (const auto& g : grid) {
    double sum = 0;
    for (std::size_t i = 0; i < sphere.size(); ++i) {
      const Vec3 source = transpose(g.matrix) * sphere.directions()[i];
      const double d = fixed[i] - floating[sphere.nearest(source)];
      sum += d * d;
    }
    out.push_back(sum);
  }
  return out;
}

// Unrelated pairs: smooth functions (many rotations score close to the best, so pruning is hard)
// and white noise, with the thesis grid and its mirror images.
std::vector<std::pair<std::vector<float>, std::vector<float>>> random_pairs(
    const ViewpointSphere& sphere) {
  std::vector<std::pair<std::vector<float>, std::vector<float>>> pairs;
  for (unsigned s = 0; s < 3; ++s) {
    pairs.emplace_back(test::sample_sphere(sphere, test::random_bumps(500 + s)),
                       test::sample_sphere(sphere, test::random_bumps(600 + s)));
  }
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  std::vector<float> a(sphere.size()), b(sphere.size());
  for (std::size_t i = 0; i < sphere.size(); ++i) a[i] = normal(rng), b[i] = normal(rng);
  pairs.emplace_back(a, b);
  return pairs;
}

TEST(Registration, ThesisGridFindsTheNaiveMinimum) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphereInterpolator interpolator(sphere);
  for (bool mirror : {false, true}) {
    RegistrationSettings settings;
    settings.mirror = mirror;
    const auto plan = make_registration_plan(3, settings);
    const auto grid = thesis_rotation_grid(5, mirror);
    for (const auto& [f, g] : random_pairs(sphere)) {
      const auto naive = naive_squared_distances(interpolator, grid, f, g);
      const auto best = std::min_element(naive.begin(), naive.end());
      const Registration r = register_spheres(*plan, f, g);
      EXPECT_NEAR(r.distance, std::sqrt(*best), 1e-6 * std::sqrt(*best));
      // The rotation reported scores the minimum too (another one only in a tie).
      const auto chosen = static_cast<std::size_t>(
          std::find_if(grid.begin(), grid.end(),
                       [&](const GridRotation& q) {
                         return q.theta_degrees == r.nearest.theta_degrees &&
                                q.phi_degrees == r.nearest.phi_degrees &&
                                q.mirrored == r.nearest.mirrored;
                       }) -
          grid.begin());
      ASSERT_LT(chosen, grid.size());
      EXPECT_NEAR(naive[chosen], *best, 1e-6 * *best);
    }
  }
}

// Two descriptors, each registered on its own in one sweep, and with one shared rotation (7.3).
TEST(Registration, TwoDescriptorsFindTheNaiveMinima) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphereInterpolator interpolator(sphere);
  const auto plan = make_registration_plan(3, {});
  const auto grid = thesis_rotation_grid(5, false);
  const auto pairs = random_pairs(sphere);
  for (std::size_t k = 0; k + 1 < pairs.size(); ++k) {
    const auto& [fa, ga] = pairs[k];
    const auto& [fb, gb] = pairs[k + 1];
    const auto na = naive_squared_distances(interpolator, grid, fa, ga);
    const auto nb = naive_squared_distances(interpolator, grid, fb, gb);
    const double best_a = std::sqrt(*std::min_element(na.begin(), na.end()));
    const double best_b = std::sqrt(*std::min_element(nb.begin(), nb.end()));
    const auto [ra, rb] = register_each(*plan, fa, ga, fb, gb);
    EXPECT_NEAR(ra.distance, best_a, 1e-6 * best_a);
    EXPECT_NEAR(rb.distance, best_b, 1e-6 * best_b);
    for (double alpha : {0.5, 0.2}) {
      double best = 1e300;
      for (std::size_t r = 0; r < grid.size(); ++r) {
        best = std::min(best, alpha * std::sqrt(na[r]) + (1 - alpha) * std::sqrt(nb[r]));
      }
      const JointRegistration j = register_jointly(*plan, fa, ga, fb, gb, alpha);
      EXPECT_NEAR(alpha * j.distance_a + (1 - alpha) * j.distance_b, best, 1e-6 * best);
    }
  }
}

TEST(Registration, RejectsMismatchedSizes) {
  const auto plan = make_registration_plan(2, {});
  const std::vector<float> small(42, 0.0f), right(162, 0.0f);
  EXPECT_THROW(register_spheres(*plan, small, right), Error);
}

}  // namespace
}  // namespace vp
