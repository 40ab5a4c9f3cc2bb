#pragma once
// Welding of bitwise-equal vertex positions: STL and most glTF/OBJ scenes repeat a corner once per
// triangle, while the channel needs a connected mesh with shared vertices.
#include <array>
#include <cstdint>
#include <unordered_map>

#include "mesh/mesh.h"

namespace vp {

/// Appends positions to a mesh, giving equal positions (-0.0 equal to +0.0) one index.
class VertexWelder {
 public:
  explicit VertexWelder(Mesh& mesh) : mesh_(mesh) {}

  /// The index of `p` in the mesh's vertices, appending it when it is new.
  std::uint32_t index_of(const Vec3& p);

 private:
  struct BitsHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      return std::hash<std::uint64_t>{}(k[0] * 0x9E3779B97F4A7C15ull ^
                                        k[1] * 0xC2B2AE3D27D4EB4Full ^ k[2]);
    }
  };
  Mesh& mesh_;
  std::unordered_map<std::array<std::uint64_t, 3>, std::uint32_t, BitsHash> welded_;
};

}  // namespace vp
