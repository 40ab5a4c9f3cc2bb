#pragma once
// An indexed triangle mesh: #V vertices and #F triangles of three vertex indices.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/vec3.h"

namespace vp {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> vertices;       ///< #V positions
  std::vector<Triangle> triangles;  ///< #F triangles, counter-clockwise seen from outside
};

/// Area of triangle t of the mesh.
double triangle_area(const Mesh& mesh, std::size_t t);
/// #F areas of all triangles.
std::vector<double> triangle_areas(const Mesh& mesh);
/// Unit normal of triangle t (zero for a degenerate one).
Vec3 triangle_normal(const Mesh& mesh, std::size_t t);
/// Centroid of triangle t.
Vec3 triangle_centroid(const Mesh& mesh, std::size_t t);
/// Total surface area.
double surface_area(const Mesh& mesh);

/// Per-vertex values from per-triangle values, each triangle weighted by its area (#V values).
std::vector<double> area_weighted_vertex_values(const Mesh& mesh,
                                                std::span<const double> per_triangle);

}  // namespace vp
