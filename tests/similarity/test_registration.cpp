#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    d.push_back(register_spheres(plan, f, g, false).distance);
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

TEST(UniformGrid, IsProperAndCoversSO3) {
  const auto grid = uniform_rotation_grid(2, 24, false);
  EXPECT_EQ(grid.size(), 162u * 24u);
  // Every random rotation lies within ~15 degrees of the grid.
  for (unsigned s = 0; s < 200; ++s) {
    const Matrix3 r = test::random_rotation(s);
    double closest = 180;
    for (const auto& g : grid) closest = std::min(closest, rotation_angle_between(g.matrix, r));
    EXPECT_LT(closest, 16.0);
  }
}

TEST(Registration, DistanceToItselfIsZero) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const auto plan = make_registration_plan(3, {});
  const auto f = test::sample_sphere(sphere, test::random_bumps(1));
  const Registration r = register_spheres(*plan, f, f, false);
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
      const Registration r = register_spheres(*plan, fixed, floating, false);
      EXPECT_LT(r.distance, 0.1 * unrelated) << theta << " " << phi;
      EXPECT_LT(rotation_angle_between(r.rotation, expected), 10.5) << theta << " " << phi;
    }
  }
}

TEST(Registration, SO3SearchRecoversRandomRotations) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  RegistrationSettings settings;
  settings.search = RotationSearch::so3;
  settings.interpolation = Interpolation::barycentric;
  const auto plan = make_registration_plan(3, settings);
  const double unrelated = unrelated_distance(*plan, sphere);
  for (unsigned seed = 0; seed < 6; ++seed) {
    const Matrix3 rotation = test::random_rotation(1000 + seed);
    const auto bumps = test::random_bumps(seed);
    const auto fixed = test::sample_sphere(sphere, bumps);
    const auto floating = test::sample_sphere(sphere, bumps, rotation);
    const Registration r = register_spheres(*plan, fixed, floating, true);
    EXPECT_LT(r.distance, 0.05 * unrelated) << seed;
    EXPECT_LT(rotation_angle_between(r.rotation, transpose(rotation)), 2.0)
        << seed << " d " << r.distance << " of " << unrelated;
  }
}

TEST(Registration, SO3DistanceIsSymmetric) {
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  RegistrationSettings settings;
  settings.search = RotationSearch::so3;
  settings.interpolation = Interpolation::barycentric;
  const auto plan = make_registration_plan(3, settings);
  for (unsigned seed = 0; seed < 4; ++seed) {
    const auto a = test::sample_sphere(sphere, test::random_bumps(300 + seed));
    const auto b =
        test::sample_sphere(sphere, test::random_bumps(400 + seed), test::random_rotation(seed));
    const double ab = register_spheres(*plan, a, b, true).distance;
    const double ba = register_spheres(*plan, b, a, true).distance;
    EXPECT_NEAR(ab, ba, 0.03 * std::max(ab, ba)) << seed;
  }
}

TEST(Registration, MirrorOptionMatchesMirrorImages) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const auto bumps = test::random_bumps(77);
  const auto fixed = test::sample_sphere(sphere, bumps);
  // A mirror image of the fixed sphere in a random orientation.
  const Matrix3 mirrored = test::random_rotation(5) * mirror_z();
  const auto floating = test::sample_sphere(sphere, bumps, mirrored);
  RegistrationSettings settings;
  settings.search = RotationSearch::so3;
  settings.interpolation = Interpolation::barycentric;
  const auto proper_only = make_registration_plan(2, settings);
  settings.mirror = true;
  const auto with_mirror = make_registration_plan(2, settings);
  const Registration r = register_spheres(*with_mirror, fixed, floating, true);
  const double without = register_spheres(*proper_only, fixed, floating, true).distance;
  EXPECT_LT(determinant(r.rotation), 0);
  EXPECT_LT(r.distance, 0.2 * without);
  EXPECT_LT(rotation_angle_between(r.rotation, transpose(mirrored)), 2.0);
}

TEST(Registration, SharedRotationAlignsBothDescriptors) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  RegistrationSettings settings;
  settings.search = RotationSearch::so3;
  settings.interpolation = Interpolation::barycentric;
  const auto plan = make_registration_plan(2, settings);
  const Matrix3 rotation = test::random_rotation(9);
  const auto a = test::random_bumps(1), b = test::random_bumps(2);
  const auto fa = test::sample_sphere(sphere, a), fb = test::sample_sphere(sphere, b);
  const auto ga = test::sample_sphere(sphere, a, rotation),
             gb = test::sample_sphere(sphere, b, rotation);
  const JointRegistration joint = register_jointly(*plan, fa, ga, fb, gb, 0.5, true);
  EXPECT_LT(rotation_angle_between(joint.rotation, transpose(rotation)), 3.0);
  // Both descriptors are aligned by the one rotation: each distance is near zero on its own scale.
  const auto unrelated_a = test::sample_sphere(sphere, test::random_bumps(3), rotation);
  EXPECT_LT(joint.distance_a, 0.1 * register_spheres(*plan, fa, unrelated_a, true).distance);
  EXPECT_LT(joint.distance_b, 0.1 * register_spheres(*plan, fb, unrelated_a, true).distance);
}

TEST(Registration, RejectsMismatchedSizes) {
  const auto plan = make_registration_plan(2, {});
  const std::vector<float> small(42, 0.0f), right(162, 0.0f);
  EXPECT_THROW(register_spheres(*plan, small, right, false), Error);
}

}  // namespace
}  // namespace vp
