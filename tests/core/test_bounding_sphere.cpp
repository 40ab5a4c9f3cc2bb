#include <gtest/gtest.h>

#include <random>

#include "mesh/bounding_sphere.h"
#include "mesh/procedural.h"

namespace vp {
namespace {

std::vector<Vec3> random_points(std::mt19937& rng, int n, double spread) {
  std::normal_distribution<double> g(0.0, spread);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.push_back({g(rng), 0.5 * g(rng) + 3, 2 * g(rng)});
  return p;
}

// Brute force: the smallest of all spheres through 2, 3 or 4 of the points that contain them all.
double brute_force_radius(const std::vector<Vec3>& p) {
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](std::vector<Vec3> support) {
    const BoundingSphere s = minimal_enclosing_sphere(support);
    for (const auto& q : p) {
      if (norm(q - s.center) > s.radius + 1e-9) return;
    }
    best = std::min(best, s.radius);
  };
  const int n = static_cast<int>(p.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      consider({p[a], p[b]});
      for (int c = b + 1; c < n; ++c) {
        consider({p[a], p[b], p[c]});
        for (int d = c + 1; d < n; ++d) consider({p[a], p[b], p[c], p[d]});
      }
    }
  return best;
}

TEST(MinimalEnclosingSphere, ContainsAllAndMatchesBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const auto points = random_points(rng, 9, 1.0 + trial);
    const BoundingSphere s = minimal_enclosing_sphere(points);
    for (const auto& q : points) EXPECT_LE(norm(q - s.center), s.radius * (1 + 1e-12));
    EXPECT_NEAR(s.radius, brute_force_radius(points), 1e-9 * s.radius);
  }
}

TEST(MinimalEnclosingSphere, SmallerThanTheBoundingBoxSphere) {
  // A right-angled corner: the box sphere is larger than the minimal one.
  const std::vector<Vec3> corner = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const BoundingSphere s = minimal_enclosing_sphere(corner);
  EXPECT_NEAR(s.radius, std::sqrt(2.0) / 2, 1e-12);
  const std::vector<Vec3> tetra = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  EXPECT_NEAR(minimal_enclosing_sphere(tetra).radius, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(norm(minimal_enclosing_sphere(tetra).center), 0.0, 1e-12);
}

TEST(MinimalEnclosingSphere, ManyPointsAndDuplicates) {
  std::mt19937 rng(11);
  auto points = random_points(rng, 20000, 2.0);
  points.insert(points.end(), points.begin(), points.begin() + 100);
  const BoundingSphere s = minimal_enclosing_sphere(points);
  int on_boundary = 0;
  for (const auto& q : points) {
    const double d = norm(q - s.center);
    EXPECT_LE(d, s.radius * (1 + 1e-12));
    on_boundary += d > s.radius * (1 - 1e-9);
  }
  EXPECT_GE(on_boundary, 2);  // a minimal sphere touches at least two points
}

TEST(Normalize, UnitSphereAtOrigin) {
  Mesh m = make_torus(5, 1, 24, 12);
  translate_mesh(m, {10, -4, 2});
  BoundingSphere original;
  const Mesh n = normalize_to_unit_sphere(m, &original);
  EXPECT_NEAR(original.radius, 6.0, 1e-9);
  EXPECT_NEAR(norm(original.center - Vec3{10, -4, 2}), 0.0, 1e-9);
  const BoundingSphere after = minimal_enclosing_sphere(n.vertices);
  EXPECT_NEAR(after.radius, 1.0, 1e-9);
  EXPECT_NEAR(norm(after.center), 0.0, 1e-9);
}

}  // namespace
}  // namespace vp
