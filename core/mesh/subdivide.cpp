#include "mesh/subdivide.h"

#include <algorithm>
#include <map>
#include <utility>

namespace vp {

Mesh subdivide_midpoint(const Mesh& mesh) {
  Mesh out;
  out.vertices = mesh.vertices;
  out.triangles.reserve(mesh.triangles.size() * 4);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint_of;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    auto [it, inserted] = midpoint_of.try_emplace(std::minmax(a, b), 0);
    if (inserted) {
      it->second = static_cast<std::uint32_t>(out.vertices.size());
      out.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]) * 0.5);
    }
    return it->second;
  };
  for (const auto& t : mesh.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]);
    const std::uint32_t bc = midpoint(t[1], t[2]);
    const std::uint32_t ca = midpoint(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace vp
