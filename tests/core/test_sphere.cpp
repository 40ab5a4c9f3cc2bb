#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/error.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {
namespace {

TEST(ViewpointSphere, CountsPerLevel) {
  const std::size_t expected[] = {12, 42, 162, 642, 2562};
  for (int level = 0; level <= 4; ++level) {
    const auto sphere = make_viewpoint_sphere(level);
    EXPECT_EQ(sphere.size(), expected[level]);
    EXPECT_EQ(viewpoint_count_for_level(level), expected[level]);
    EXPECT_EQ(level_for_viewpoint_count(expected[level]), level);
    // Euler: a triangulated sphere has 2N - 4 faces.
    EXPECT_EQ(sphere.faces.size(), 2 * sphere.size() - 4);
  }
  EXPECT_THROW(level_for_viewpoint_count(100), Error);
  EXPECT_THROW(make_viewpoint_sphere(-1), Error);
}

TEST(ViewpointSphere, PositionsOnRadiusAndDistinct) {
  const auto sphere = make_viewpoint_sphere(3, 3.0);
  std::set<std::tuple<long, long, long>> seen;
  for (const auto& p : sphere.positions) {
    EXPECT_NEAR(norm(p), 3.0, 1e-12);
    seen.insert({std::lround(p.x * 1e6), std::lround(p.y * 1e6), std::lround(p.z * 1e6)});
  }
  EXPECT_EQ(seen.size(), sphere.size());
}

TEST(ViewpointSphere, NeighboursAreSymmetricFiveOrSix) {
  const auto sphere = make_viewpoint_sphere(3);
  int fives = 0;
  for (std::uint32_t v = 0; v < sphere.size(); ++v) {
    const auto& n = sphere.neighbours[v];
    ASSERT_TRUE(n.size() == 5 || n.size() == 6) << v;
    fives += n.size() == 5;
    for (const auto u : n) {
      EXPECT_NE(u, v);
      const auto& back = sphere.neighbours[u];
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), v));
      // Neighbours are close: nothing farther than twice the shortest edge at this level.
      EXPECT_LT(norm(sphere.positions[u] - sphere.positions[v]), 0.5);
    }
  }
  EXPECT_EQ(fives, 12);  // only the icosahedron's vertices have five
}

TEST(ViewpointSphere, CoarserLevelsArePrefixes) {
  const auto fine = make_viewpoint_sphere(4);
  for (int level = 0; level < 4; ++level) {
    const auto coarse = make_viewpoint_sphere(level);
    for (std::size_t i = 0; i < coarse.size(); ++i) {
      EXPECT_NEAR(norm(coarse.positions[i] - fine.positions[i]), 0.0, 1e-12);
    }
  }
}

TEST(ViewpointSphere, MirrorSymmetric) {
  // The layout is symmetric under x -> -x (used by symmetry tests of the measures).
  const auto sphere = make_viewpoint_sphere(3);
  for (const auto& p : sphere.positions) {
    const auto m = nearest_viewpoint(sphere, {-p.x, p.y, p.z});
    EXPECT_NEAR(norm(sphere.positions[m] - Vec3{-p.x, p.y, p.z}), 0.0, 1e-9);
  }
}

TEST(ViewpointSphere, NearestViewpoint) {
  const auto sphere = make_viewpoint_sphere(2);
  for (std::uint32_t v = 0; v < sphere.size(); ++v) {
    EXPECT_EQ(nearest_viewpoint(sphere, sphere.positions[v] * 0.1), v);
  }
}

}  // namespace
}  // namespace vp
