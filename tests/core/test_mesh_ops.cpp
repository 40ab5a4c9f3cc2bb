#include <gtest/gtest.h>

#include "mesh/adjacency.h"
#include "mesh/procedural.h"
#include "mesh/subdivide.h"

namespace vp {
namespace {

TEST(Subdivide, FourTimesTrianglesSameSurface) {
  const Mesh cube = make_cube();
  const Mesh fine = subdivide_midpoint(cube);
  EXPECT_EQ(fine.triangles.size(), 4 * cube.triangles.size());
  // Closed mesh: V - E + F = 2 stays true; E = 3F/2.
  const long v = static_cast<long>(fine.vertices.size()),
             f = static_cast<long>(fine.triangles.size());
  EXPECT_EQ(v - 3 * f / 2 + f, 2);
  EXPECT_NEAR(surface_area(fine), surface_area(cube), 1e-12);
  for (std::size_t t = 0; t < fine.triangles.size(); ++t) {
    // Each child keeps its parent's orientation.
    const Vec3 parent = triangle_normal(cube, t / 4);
    EXPECT_NEAR(dot(triangle_normal(fine, t), parent), 1.0, 1e-12);
  }
}

TEST(Adjacency, ClosedMeshHasThreeEdgeNeighbours) {
  const Mesh sphere = make_icosphere(2);
  const auto edges = edge_adjacent_triangles(sphere);
  const auto rings = vertex_ring_triangles(sphere);
  for (std::uint32_t t = 0; t < sphere.triangles.size(); ++t) {
    EXPECT_EQ(edges[t].size(), 3u);
    EXPECT_GE(rings[t].size(), 9u);  // 3 edge neighbours + the triangles around each corner
    for (const auto u : edges[t]) {
      EXPECT_TRUE(std::binary_search(edges[u].begin(), edges[u].end(), t));
      EXPECT_TRUE(std::binary_search(rings[t].begin(), rings[t].end(), u));
    }
  }
}

TEST(Procedural, ShapesAreClosedAndOriented) {
  for (const Mesh& m :
       {make_cube(), make_box(1, 2, 3, 3), make_icosphere(2), make_torus(2, 0.5, 16, 8),
        make_cylinder(1, 2, 16), make_cup(1, 1.5, 0.15, 24)}) {
    // Closed: every edge shared by exactly two triangles.
    for (const auto& n : edge_adjacent_triangles(m)) EXPECT_EQ(n.size(), 3u);
    // Outward: the divergence theorem gives a positive volume.
    double volume = 0;
    for (const auto& t : m.triangles) {
      volume += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
    }
    EXPECT_GT(volume, 0);
  }
  EXPECT_NEAR(surface_area(make_box(1, 2, 3, 2)), 8 * (1 * 2 + 2 * 3 + 1 * 3), 1e-9);
}

}  // namespace
}  // namespace vp
