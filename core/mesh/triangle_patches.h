#pragma once
// A clustering O^ of a mesh's triangles into edge-connected patches of about equal area (thesis
// 3.2: by the data processing inequality (2.4) any clustering of O gives a channel V -> O^ with
// I(V,O^) <= I(V,O)). The partition depends only on the connectivity, the triangles' areas and
// their order, so it is the same for any rotation, translation or uniform scaling of the mesh.
#include <cstdint>
#include <span>
#include <vector>

namespace vp {

/// Patch id of every triangle (#F, ids 0..P-1 in the order the patches were started). Each patch
/// grows breadth-first over `adjacency` (edge-adjacent triangles, mesh/adjacency.h) from the
/// lowest-numbered triangle not yet taken until its area reaches total / `target_count`; a
/// component or a leftover region smaller than that is a patch of its own, and a triangle larger
/// than the target is one. Throws invalid_argument when the sizes disagree or target_count is 0.
std::vector<std::uint32_t> equal_area_patches(
    std::span<const double> areas, const std::vector<std::vector<std::uint32_t>>& adjacency,
    std::size_t target_count);

/// P: one more than the largest id (0 for no triangles).
std::size_t patch_count(std::span<const std::uint32_t> patch_of_triangle);

}  // namespace vp
