#pragma once
// The sphere of viewpoints: an icosahedron subdivided `level` times (levels 0..4 give 12, 42, 162,
// 642, 2562 viewpoints), projected onto a sphere of radius 3.
//
// Ids are deterministic: the 12 icosahedron vertices first (in the order of make_icosahedron), then
// each subdivision appends the midpoints of the previous level's edges in the order the edges are
// met walking the faces in order, each face's edges (a,b), (b,c), (c,a). So the first
// viewpoint_count_for_level(k) ids of a finer sphere are exactly the viewpoints of level k.
#include <array>
#include <cstdint>
#include <vector>

#include "common/vec3.h"

namespace vp {

struct ViewpointSphere {
  int level = 0;
  double radius = 3.0;
  std::vector<Vec3> positions;  ///< #N viewpoint positions (|p| = radius)
  std::vector<std::vector<std::uint32_t>>
      neighbours;                                   ///< #N lists of icosphere neighbours (5 or 6)
  std::vector<std::array<std::uint32_t, 3>> faces;  ///< spherical triangles of the layout

  std::size_t size() const { return positions.size(); }
};

/// Number of viewpoints at a subdivision level: 10 * 4^level + 2.
std::size_t viewpoint_count_for_level(int level);
/// The level whose sphere has exactly `count` viewpoints; throws invalid_argument otherwise.
int level_for_viewpoint_count(std::size_t count);
/// Builds the viewpoint sphere (level 0..6).
ViewpointSphere make_viewpoint_sphere(int level, double radius = 3.0);
/// Index of the viewpoint nearest to direction `direction` (any length), by brute force.
std::uint32_t nearest_viewpoint(const ViewpointSphere& sphere, const Vec3& direction);

}  // namespace vp
