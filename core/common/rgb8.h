#pragma once
// An 8-bit RGB colour: of a pixel (render/image.h), a mesh vertex (mesh/write_mesh.h), a colour
// map.
#include <array>
#include <cstdint>

namespace vp {

using Rgb8 = std::array<std::uint8_t, 3>;

}  // namespace vp
