#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "mesh/load_mesh.h"

namespace vp {

namespace {

void check_vertices_finite(const Mesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!is_finite(mesh.vertices[i])) {
      throw Error(ErrorCode::bad_input,
                  "vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
}

void check_indices(const Mesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const auto index : mesh.triangles[t]) {
      if (index >= n) {
        throw Error(ErrorCode::bad_input, "triangle " + std::to_string(t) + " refers to vertex " +
                                              std::to_string(index) + " of " + std::to_string(n));
      }
    }
  }
}

// Squared length of the bounding-box diagonal: the scale below which an area counts as zero.
double bounding_box_diagonal_squared(const Mesh& mesh) {
  Vec3 lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  return squared_norm(hi - lo);
}

}  // namespace

LoadedMesh validate_mesh(Mesh mesh, const LoadOptions& options) {
  if (mesh.triangles.empty()) throw Error(ErrorCode::bad_input, "mesh has no triangles");
  if (mesh.vertices.empty()) throw Error(ErrorCode::bad_input, "mesh has no vertices");
  if (mesh.triangles.size() > options.max_triangles) {
    throw Error(ErrorCode::too_large, "mesh has " + std::to_string(mesh.triangles.size()) +
                                          " triangles, over the limit of " +
                                          std::to_string(options.max_triangles));
  }
  check_vertices_finite(mesh);
  check_indices(mesh);

  LoadedMesh out;
  out.input_triangles = mesh.triangles.size();
  // A triangle whose area is below this (relative to the model's size) has no visible extent.
  const double min_area = 1e-14 * bounding_box_diagonal_squared(mesh);
  std::vector<Triangle> kept;
  kept.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    if (repeated || !(triangle_area(mesh, t) > min_area)) continue;
    kept.push_back(tri);
  }
  out.degenerate_dropped = mesh.triangles.size() - kept.size();
  if (kept.empty()) {
    throw Error(ErrorCode::bad_input, "all " + std::to_string(mesh.triangles.size()) +
                                          " triangles are degenerate (zero area)");
  }

  // Drop vertices no triangle uses, renumbering the rest in order.
  std::vector<std::uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
  for (const auto& tri : kept) {
    for (const auto v : tri) remap[v] = 0;
  }
  std::vector<Vec3> vertices;
  vertices.reserve(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (remap[v] == UINT32_MAX) continue;
    remap[v] = static_cast<std::uint32_t>(vertices.size());
    vertices.push_back(mesh.vertices[v]);
  }
  for (auto& tri : kept) {
    for (auto& v : tri) v = remap[v];
  }
  out.unreferenced_vertices = mesh.vertices.size() - vertices.size();
  out.mesh.vertices = std::move(vertices);
  out.mesh.triangles = std::move(kept);
  return out;
}

}  // namespace vp
