#pragma once
// Neighbourhoods of triangles, for mesh saliency (5.6).
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace vp {

/// For each triangle, the triangles that share an edge with it (#F lists, sorted, no self).
std::vector<std::vector<std::uint32_t>> edge_adjacent_triangles(const Mesh& mesh);

/// For each triangle, the triangles that share at least one vertex with it (#F lists, sorted, no
/// self).
std::vector<std::vector<std::uint32_t>> vertex_ring_triangles(const Mesh& mesh);

}  // namespace vp
