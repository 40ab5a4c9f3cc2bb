#include "mesh/adjacency.h"

#include <algorithm>
#include <unordered_map>

namespace vp {

namespace {

void sort_unique_without(std::vector<std::uint32_t>& list, std::uint32_t self) {
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  list.erase(std::remove(list.begin(), list.end(), self), list.end());
}

}  // namespace

std::vector<std::vector<std::uint32_t>> edge_adjacent_triangles(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> by_edge;
  by_edge.reserve(mesh.triangles.size() * 3 / 2 + 1);
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = std::minmax(tri[k], tri[(k + 1) % 3]);
      by_edge[(static_cast<std::uint64_t>(a) << 32) | b].push_back(t);
    }
  }
  std::vector<std::vector<std::uint32_t>> out(mesh.triangles.size());
  for (const auto& [edge, triangles] : by_edge) {
    for (const auto t : triangles) {
      for (const auto u : triangles) {
        if (u != t) out[t].push_back(u);
      }
    }
  }
  for (std::uint32_t t = 0; t < out.size(); ++t) sort_unique_without(out[t], t);
  return out;
}

std::vector<std::vector<std::uint32_t>> vertex_ring_triangles(const Mesh& mesh) {
  std::vector<std::vector<std::uint32_t>> around_vertex(mesh.vertices.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const auto v : mesh.triangles[t]) around_vertex[v].push_back(t);
  }
  std::vector<std::vector<std::uint32_t>> out(mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const auto v : mesh.triangles[t]) {
      out[t].insert(out[t].end(), around_vertex[v].begin(), around_vertex[v].end());
    }
    sort_unique_without(out[t], t);
  }
  return out;
}

}  // namespace vp
