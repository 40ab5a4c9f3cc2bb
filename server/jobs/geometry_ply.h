#pragma once
// The analysed geometry that GET /api/models/{id}/geometry serves: the mesh as the loader read it
// (welded vertices in its order, degenerate triangles dropped, so per-vertex values line up), as
// binary PLY. Written once from the validated upload; files stored by older servers are parsed
// once more, on the first request for them.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mesh/load_mesh.h"

namespace vp::server {

std::vector<std::byte> geometry_ply(const Mesh& mesh);

/// Loads a stored file with the ingestion's loader and settings and returns its geometry PLY.
std::vector<std::byte> geometry_ply_of_file(std::span<const std::byte> file,
                                            const std::string& format, const LoadOptions& options);

}  // namespace vp::server
