#include "mesh/weld_vertices.h"

#include <cstring>

namespace vp {

std::uint32_t VertexWelder::index_of(const Vec3& p) {
  std::array<std::uint64_t, 3> key{};
  // +0.0 for -0.0 so the two weld; NaN is rejected later by validation anyway.
  const double c[3] = {p.x + 0.0, p.y + 0.0, p.z + 0.0};
  std::memcpy(key.data(), c, sizeof c);
  auto [it, inserted] = welded_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
  if (inserted) mesh_.vertices.push_back(p);
  return it->second;
}

}  // namespace vp
