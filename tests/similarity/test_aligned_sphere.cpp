// The match's sphere turned onto the query's viewpoints: identity leaves it alone, a rotation of a
// smooth field is undone, and the difference's norm is the distance registration reports for the
// same rotation.
#include <gtest/gtest.h>

#include <cmath>

#include "similarity/aligned_sphere.h"
#include "similarity/registration.h"

namespace vp {
namespace {

/// A smooth, asymmetric field on the unit sphere.
double field(const Vec3& d) {
  const Vec3 u = normalized(d);
  return 0.7 * u.x * u.x + 0.4 * u.y - 0.25 * u.z * u.x + 0.1;
}

TEST(AlignedSphere, IdentityKeepsTheValues) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const SphereInterpolator interpolator(sphere);
  std::vector<double> values(sphere.size());
  for (std::size_t v = 0; v < values.size(); ++v) values[v] = field(sphere.positions[v]);
  for (const Interpolation interpolation : {Interpolation::nearest, Interpolation::barycentric}) {
    const std::vector<double> aligned =
        aligned_sphere(interpolator, values, Matrix3{}, interpolation);
    for (std::size_t v = 0; v < values.size(); ++v) EXPECT_NEAR(aligned[v], values[v], 1e-6);
  }
}

TEST(AlignedSphere, TurningAMatchBackUndoesItsRotation) {
  // The match is the query's field turned by R^T: match(x) = field(R x). Turned by R it is the
  // query again, up to the interpolation's error.
  const ViewpointSphere sphere = make_viewpoint_sphere(3);
  const SphereInterpolator interpolator(sphere);
  const Matrix3 rotation = rotation_about_axis(normalized(Vec3{1, 2, -0.5}), 1.1);
  std::vector<double> query(sphere.size()), match(sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    query[v] = field(sphere.positions[v]);
    match[v] = field(rotation * sphere.positions[v]);
  }
  double worst_nearest = 0, worst_barycentric = 0, unturned = 0;
  const auto nearest = aligned_sphere(interpolator, match, rotation, Interpolation::nearest);
  const auto blended = aligned_sphere(interpolator, match, rotation, Interpolation::barycentric);
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    worst_nearest = std::max(worst_nearest, std::abs(nearest[v] - query[v]));
    worst_barycentric = std::max(worst_barycentric, std::abs(blended[v] - query[v]));
    unturned = std::max(unturned, std::abs(match[v] - query[v]));
  }
  EXPECT_LT(worst_barycentric, 0.02);
  EXPECT_LT(worst_barycentric, worst_nearest);
  EXPECT_LT(worst_nearest, 0.2);
  EXPECT_GT(unturned, 0.3);  // without turning, the spheres really differ
}

TEST(AlignedSphere, TheDifferenceNormIsTheRegisteredDistanceAtThatRotation) {
  const ViewpointSphere sphere = make_viewpoint_sphere(2);
  const Matrix3 rotation = thesis_rotation(35, 60);
  std::vector<float> fixed(sphere.size()), floating(sphere.size());
  for (std::size_t v = 0; v < sphere.size(); ++v) {
    fixed[v] = static_cast<float>(field(sphere.positions[v]));
    floating[v] = static_cast<float>(
        field(Vec3{sphere.positions[v].z, sphere.positions[v].x, sphere.positions[v].y}));
  }
  for (const Interpolation interpolation : {Interpolation::nearest, Interpolation::barycentric}) {
    RegistrationSettings settings;
    settings.interpolation = interpolation;
    const auto plan = make_registration_plan(2, settings);
    const std::vector<double> fixed_values(fixed.begin(), fixed.end());
    const std::vector<double> floating_values(floating.begin(), floating.end());
    const auto difference = sphere_difference(
        fixed_values,
        aligned_sphere(plan->interpolator(), floating_values, rotation, interpolation));
    double squared = 0;
    for (const double d : difference) squared += d * d;
    EXPECT_NEAR(squared, plan->squared_distance(rotation, fixed, floating), 1e-4 * (1 + squared));
  }
}

}  // namespace
}  // namespace vp
